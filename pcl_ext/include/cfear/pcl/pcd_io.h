#pragma once
// PCD files of the project's point types, written atomically (temporary file + rename) so a
// failed or interrupted run never leaves a truncated PCD behind; a dataset sequence converted
// to one PCD per scan (cfear_convert).
#include <pcl/point_cloud.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/k_strongest.h"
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

struct PcdConversion {
  bool dense = false;  // the whole polar scan as an organized cloud, else the k-strongest points
  PcdEncoding encoding = PcdEncoding::kBinary;
  KStrongestParams filter;
};
// The name (less .pcd) writeScansAsPcd gives scan i, `scan` as read: its stamp, as the dataset
// names scans (Oxford and Boreas microseconds, MulRan nanoseconds), and for RADIATE, whose files
// are frame numbers (000001.png), the frame's time from Navtech_Polar.txt in microseconds.
std::string pcdFileStem(const ScanSequence& sequence, std::size_t i, const PolarScan& scan);

// Writes <folder>/<pcdFileStem>.pcd for scans [0, scans) and, if the sequence has ground truth,
// ground_truth.tum and ground_truth_kitti.txt (one pose per scan); `after_scan(i)` follows
// every scan. Returns the number of points written.
std::size_t writeScansAsPcd(const ScanSequence& sequence, std::size_t scans,
                            const std::filesystem::path& folder, const PcdConversion& conversion,
                            const std::function<void(std::size_t)>& after_scan = {});

}  // namespace cfear
