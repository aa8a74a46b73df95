#pragma once
// PCD files of the project's point types, written atomically (temporary file + rename) so a
// failed or interrupted run never leaves a truncated PCD behind. (A dataset converted to one
// PCD per scan is cfear_convert's: tools/scans_to_pcd.h.)
#include <pcl/point_cloud.h>

#include <string>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pcl/point_types.h"

namespace cfear {

enum class PcdEncoding { kBinary, kAscii };

void savePcdAtomically(const std::string& path, const pcl::PointCloud<PointRadar>& cloud,
                       PcdEncoding encoding = PcdEncoding::kBinary);
// Throws cfear::Error naming the file if it cannot be read as a PointRadar cloud.
void loadPcd(const std::string& path, pcl::PointCloud<PointRadar>& cloud);

// Surface points as cfear::PointSurface (the keyframe map of a run), binary.
void saveSurfacePcd(const std::string& path, const std::vector<SurfaceFeature>& features);
std::vector<SurfaceFeature> loadSurfacePcd(const std::string& path);

}  // namespace cfear
