#pragma once
// PCD output for the project's point type, written atomically (temporary file + rename) so
// a failed or interrupted run never leaves a truncated PCD behind.
#include <pcl/point_cloud.h>

#include <string>

#include "cfear/pcl/point_types.h"

namespace cfear {

enum class PcdEncoding { kBinary, kAscii };

void savePcdAtomically(const std::string& path, const pcl::PointCloud<PointRadar>& cloud,
                       PcdEncoding encoding = PcdEncoding::kBinary);
// Throws cfear::Error naming the file if it cannot be read as a PointRadar cloud.
void loadPcd(const std::string& path, pcl::PointCloud<PointRadar>& cloud);

}  // namespace cfear
