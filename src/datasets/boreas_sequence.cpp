// Boreas: radar/<us>.png named by the middle azimuth (row 199), applanix/radar_poses.csv.
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "datasets/sequence_detail.h"

namespace cfear {

namespace {

class BoreasSequence : public ScanSequence {
 public:
  BoreasSequence(const std::string& folder, const SequenceOptions& options)
      : ScanSequence(DatasetKind::kBoreas, folder), options_(options) {
    entries_ = detail::listStampedFiles(folder + "/radar", ".png", 1);
    const std::string gt_path = folder + "/applanix/radar_poses.csv";
    if (options.load_ground_truth && detail::isFile(gt_path) && !entries_.empty()) {
      std::vector<std::int64_t> stamps;
      for (const auto& e : entries_) stamps.push_back(e.name_stamp_us);
      ground_truth_ = boreasPlanarTrajectory(readBoreasRadarPoses(gt_path), stamps, gt_path);
      ground_truth_path_ = gt_path;
    }
  }

  PolarScan read(std::size_t i) const override {
    return decodeBoreasScan(entry(i).path, options_.range_resolution_m);
  }

 private:
  SequenceOptions options_;
};

}  // namespace

// Decodes one Boreas PNG; the sensor follows from the width and the resolution from the
// sensor and date (CIR304-H: 0.0596 m before 2021-09-21, 0.04381 m after; RAS6: 0.04381 m).
PolarScan decodeBoreasScan(const std::string& path, double resolution_override_m) {
  PolarScan scan = decodeNavtechPng(path, {kBoreasCir304Bins, kBoreasRas6Bins},
                                    /*flag_is_valid=*/false);
  scan.sensor = boreasSensorName(scan.num_bins);
  scan.range_resolution_m = boreasRangeResolution_m(scan.num_bins, scan.azimuth_time_us.front());
  if (resolution_override_m > 0) scan.range_resolution_m = resolution_override_m;
  scan.range_offset_m = kBoreasRangeOffset_m;
  scan.spin = SpinDirection::kClockwise;
  return scan;
}

std::unique_ptr<ScanSequence> openBoreasSequence(const std::string& folder,
                                                 const SequenceOptions& options) {
  return std::make_unique<BoreasSequence>(folder, options);
}

}  // namespace cfear
