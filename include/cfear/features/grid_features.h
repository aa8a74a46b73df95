#pragma once
// CFEAR's oriented surface points of a scan (docs/method.md, step 3), as the authors'
// release computes them: the unweighted centroid of the points in each cell of a grid of
// size r, then for each centroid every point within r of it (so neighbouring cells share
// points), and the weighted statistics of those points (surface_feature.h). A cell becomes
// a feature only if its points pass the validity tests.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cfear/features/hash_grid.h"
#include "cfear/features/radar_point.h"
#include "cfear/features/surface_feature.h"

namespace cfear {

// Keeps its buffers between scans, so the per-scan loop allocates nothing once warm.
class GridFeatureExtractor {
 public:
  // Overwrites `features` with one surface point per valid cell, in the points' frame,
  // ordered by cell. Normals face `sensor`. Non-finite points are ignored; points too far out
  // to hash (2^30 cells, 3.2e9 m for 3 m cells) start no cell.
  void extract(const RadarPoints& points, const SurfaceFeatureParams& params,
               std::vector<SurfaceFeature>& features,
               const Eigen::Vector2d& sensor = Eigen::Vector2d::Zero());

 private:
  std::vector<HashGrid::Point> finite_;
  std::vector<HashGrid::Cell> cells_;
  HashGrid grid_;
  SurfaceFeatureAccumulator accumulator_;
};

// Throws cfear::Error unless the parameters are within the configuration file's bounds;
// GridFeatureExtractor::extract and gridSurfaceFeatures call it.
void validateSurfaceFeatureParams(const SurfaceFeatureParams& params);

// The same, for a single call.
std::vector<SurfaceFeature> gridSurfaceFeatures(const RadarPoints& points,
                                                const SurfaceFeatureParams& params);

}  // namespace cfear
