#pragma once
// keyframe_map.pcd written while a run goes on: surface points are appended to a binary PCD
// file as keyframes are made, so a long run's memory does not grow with the distance driven
// (a simulated 10 km drive peaked at 307 MB with the map kept in memory, 95 MB without). The layout
// is that of cfear::PointSurface (pcl_ext/include/cfear/pcl/point_types.h: x y z normal_x normal_y
// normal_z cov[4] num_points planarity intensity, all float); PCL reads the fields by name. The
// point counts in the header are written fixed-width and filled in by close(), so no second pass
// over the data is needed. Every write is checked; a failure is a cfear::Error naming the file.
#include <cstdio>
#include <string>
#include <vector>

#include "cfear/features/surface_feature.h"

namespace cfear {

class SurfacePcdStream {
 public:
  explicit SurfacePcdStream(std::string path);  // creates the file (throws cfear::Error)
  ~SurfacePcdStream();                          // closes without the final counts on failure
  SurfacePcdStream(const SurfacePcdStream&) = delete;
  SurfacePcdStream& operator=(const SurfacePcdStream&) = delete;

  void append(const std::vector<SurfaceFeature>& features);
  std::size_t points() const { return points_; }
  // Writes the point counts into the header and closes; throws cfear::Error on any failure.
  void close();

 private:
  void fail(const std::string& what);
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t points_ = 0;
  std::vector<float> record_;
};

}  // namespace cfear
