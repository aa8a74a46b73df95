// MulRan: sensor_data/radar/polar/<ns>.png (or a folder of <ns>.csv ray files) and
// global_pose.csv at the sequence root.
#include <cmath>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "datasets/sequence_detail.h"
#include "text_fields.h"

namespace cfear {

namespace {

class MulranSequence : public ScanSequence {
 public:
  MulranSequence(const std::string& folder, const SequenceOptions& options)
      : ScanSequence(DatasetKind::kMulran, folder), options_(options) {
    const std::string polar = folder + "/sensor_data/radar/polar";
    ray_csv_ = !detail::isDirectory(polar);
    entries_ =
        detail::listStampedFiles(ray_csv_ ? folder : polar, ray_csv_ ? ".csv" : ".png", 1000);
    std::string gt_path = folder + "/global_pose.csv";
    if (!detail::isFile(gt_path)) gt_path = folder + "/gt/global_pose.csv";
    if (options.load_ground_truth && detail::isFile(gt_path) && !entries_.empty()) {
      // Poses at the scans' mid-sweep times, computed from the file name exactly as
      // decodeMulranPolarPng assigns azimuth times (whole microseconds).
      std::vector<std::int64_t> times_ns;
      for (const auto& e : entries_) {
        std::int64_t name_ns = 0;
        detail::parseTimestamp_ns(e.name, name_ns);
        times_ns.push_back(mulranScanTimestamp_us(name_ns) * 1000);
      }
      ground_truth_ = mulranPlanarTrajectory(readMulranGlobalPose(gt_path), times_ns, gt_path);
      ground_truth_path_ = gt_path;
    }
  }

  PolarScan read(std::size_t i) const override {
    return ray_csv_ ? readMulranRayCsv(entry(i).path, options_.range_resolution_m)
                    : decodeMulranPolarPng(entry(i).path, options_.range_resolution_m);
  }

 private:
  SequenceOptions options_;
  bool ray_csv_ = false;
};

}  // namespace

std::unique_ptr<ScanSequence> openMulranSequence(const std::string& folder,
                                                 const SequenceOptions& options) {
  return std::make_unique<MulranSequence>(folder, options);
}

}  // namespace cfear
