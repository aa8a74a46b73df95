#pragma once
// cfear_convert's engine: a dataset sequence as one PCD per scan (the k-strongest points, or the
// whole polar scan as an organized cloud), with its ground truth beside them.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/k_strongest.h"
#include "cfear/pcl/pcd_io.h"

namespace cfear {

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
