// Oxford Radar RobotCar: radar/<us>.png named by the first azimuth's timestamp,
// radar.timestamps listing "<us> <valid>" per scan, gt/radar_odometry.csv.
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "datasets/sequence_detail.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

namespace {

class OxfordSequence : public ScanSequence {
 public:
  OxfordSequence(const std::string& folder, const SequenceOptions& options)
      : ScanSequence(DatasetKind::kOxford, folder), options_(options) {
    const std::string list_path = folder + "/radar.timestamps";
    const auto lines = detail::readLines(list_path, "Oxford radar.timestamps");
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto first = lines[i].find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      const std::string token =
          lines[i].substr(first, lines[i].find_first_of(" \t", first) - first);
      std::int64_t stamp = 0;
      if (!detail::parseTimestamp_us(token, stamp))
        detail::failAt(list_path, i, "'" + token + "' is not a timestamp");
      if (!entries_.empty() && stamp <= entries_.back().name_stamp_us)
        detail::failAt(
            list_path, i,
            std::string(stamp == entries_.back().name_stamp_us ? "duplicate" : "non-monotonic") +
                " timestamp " + token + " (previous " + entries_.back().name + ")");
      const std::string path = folder + "/radar/" + token + ".png";
      if (!detail::isFile(path))
        detail::failAt(list_path, i,
                       "scan " + token + " is listed but radar/" + token + ".png is missing");
      entries_.push_back({path, token, stamp});
    }
    const std::string gt_path = folder + "/gt/radar_odometry.csv";
    if (options.load_ground_truth && detail::isFile(gt_path)) {
      std::vector<std::int64_t> stamps;
      for (const auto& e : entries_) stamps.push_back(e.name_stamp_us);
      ground_truth_ = chainOxfordRadarOdometry(readOxfordRadarOdometry(gt_path), stamps, gt_path);
      ground_truth_path_ = gt_path;
    }
  }

  PolarScan read(std::size_t i) const override {
    const ScanEntry& e = entry(i);
    PolarScan scan = decodeOxfordScan(e.path, options_.range_resolution_m);
    if (scan.azimuth_time_us.front() != e.name_stamp_us)
      throw Error(e.path, "first azimuth timestamp " +
                              std::to_string(scan.azimuth_time_us.front()) +
                              " does not match the file name (Oxford names scans by it)");
    return scan;
  }

 private:
  SequenceOptions options_;
};

}  // namespace

PolarScan decodeOxfordScan(const std::string& path, double resolution_override_m) {
  PolarScan scan = decodeNavtechPng(path, {kOxfordBins}, /*flag_is_valid=*/true);
  scan.range_resolution_m = resolution_override_m > 0 ? resolution_override_m : kOxfordResolution_m;
  scan.spin = SpinDirection::kClockwise;
  scan.sensor = "CTS350-X";
  return scan;
}

std::unique_ptr<ScanSequence> openOxfordSequence(const std::string& folder,
                                                 const SequenceOptions& options) {
  return std::make_unique<OxfordSequence>(folder, options);
}

}  // namespace cfear
