#include "cfear/datasets/bag_sequence.h"

#include <filesystem>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/error.h"
#include "datasets/bag_io.h"

namespace fs = std::filesystem;

namespace cfear {

namespace detail {

std::string listTopics(const std::vector<BagTopic>& topics) {
  std::string s;
  for (const BagTopic& t : topics) s += (s.empty() ? "" : ", ") + t.name + " (" + t.type + ")";
  return s.empty() ? "none" : s;
}

bool BagMessages::hasTopic(const std::string& name) const {
  for (const BagTopic& t : topics())
    if (t.name == name) return true;
  return false;
}

}  // namespace detail

namespace {

bool hasExtension(const fs::path& p, const char* extension) { return p.extension() == extension; }

// The .db3 files of a folder.
std::vector<fs::path> db3Files(const fs::path& folder) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(folder, ec))
    if (hasExtension(item.path(), ".db3") && item.is_regular_file(ec)) found.push_back(item.path());
  return found;
}

std::int64_t floorDiv1000(std::int64_t t) { return t / 1000 - (t % 1000 < 0 ? 1 : 0); }

class BagSequence : public ScanSequence {
 public:
  BagSequence(const std::string& path, const std::string& file, const BagOptions& options)
      : ScanSequence(DatasetKind::kBag, path), options_(options), file_(file) {
    messages_ = hasExtension(file, ".bag") ? detail::openRos1Messages(file)
                                           : detail::openRos2Messages(file);
    const std::string& topic = options.scan_topic;
    if (!messages_->hasTopic(topic))
      throw Error(file, "has no topic " + topic +
                            " (its topics: " + detail::listTopics(messages_->topics()) + ")");
    const std::size_t count = messages_->select(topic, detail::RosType::kImage);
    if (count == 0) throw Error(file, "topic " + topic + " has no messages");
    if (options.sensor != DatasetKind::kAuto && options.sensor != DatasetKind::kBag) {
      // The first scan as the defaults read it says how wide the scans are and when they start.
      const PolarScan first = polarScanFromImage(messages_->image(topic, 0, whereIs(topic, 0)),
                                                 options_.scan, whereIs(topic, 0));
      options_.scan = sensorScanOptions(options.sensor, first.num_bins,
                                        first.azimuth_time_us.front(), options_.scan);
      kind_ = options.sensor;
    }
    if (options.range_resolution_m > 0)
      options_.scan.range_resolution_m = options.range_resolution_m;
    std::vector<std::int64_t> scan_times_us;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string where = whereIs(topic, i);
      const ImageMessage image = messages_->image(topic, i, where);
      const PolarScan scan = polarScanFromImage(image, options_.scan, where);
      const std::int64_t stamp_us = floorDiv1000(image.stamp_ns);
      if (!entries_.empty() && stamp_us <= entries_.back().name_stamp_us)
        throw Error(where, "header stamp " + scan.name + " us is not after the previous " +
                               "message's " + entries_.back().name + " us (stamps must increase)");
      entries_.push_back({file, scan.name, stamp_us});
      scan_times_us.push_back(scan.timestamp_us);
    }
    if (options.load_ground_truth && messages_->hasTopic(options.gt_topic))
      loadGroundTruth(scan_times_us);
  }

  PolarScan read(std::size_t i) const override {
    const std::string where = whereIs(options_.scan_topic, i);
    return polarScanFromImage(messages_->image(options_.scan_topic, i, where), options_.scan,
                              where);
  }

 private:
  std::string whereIs(const std::string& topic, std::size_t i) const {
    return file_ + " (topic " + topic + ", message " + std::to_string(i) + ")";
  }

  void loadGroundTruth(const std::vector<std::int64_t>& scan_times_us) {
    const std::string& topic = options_.gt_topic;
    const std::size_t count = messages_->select(topic, detail::RosType::kOdometry);
    std::vector<OdometryMessage> odometry;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string where = whereIs(topic, i);
      odometry.push_back(messages_->odometry(topic, i, where));
      if (i > 0 && odometry[i].stamp_ns <= odometry[i - 1].stamp_ns)
        throw Error(where, "header stamp " + std::to_string(odometry[i].stamp_ns) +
                               " ns is not after the previous message's " +
                               std::to_string(odometry[i - 1].stamp_ns) +
                               " ns (stamps must increase)");
    }
    ground_truth_path_ = file_ + " topic " + topic;
    ground_truth_ = groundTruthAtScans(odometry, scan_times_us, ground_truth_path_);
  }

  BagOptions options_;
  std::string file_;
  std::unique_ptr<detail::BagMessages> messages_;
};

}  // namespace

BagScanOptions sensorScanOptions(DatasetKind dataset, int bins, std::int64_t first_stamp_us,
                                 BagScanOptions base) {
  switch (dataset) {
    case DatasetKind::kOxford:
      base.range_resolution_m = kOxfordResolution_m;
      base.range_offset_m = 0;
      base.spin = SpinDirection::kClockwise;
      base.sensor = "CTS350-X";
      base.flag_is_valid = true;
      break;
    case DatasetKind::kBoreas:  // the folder reader's rule (dataset_constants.h)
      base.sensor = boreasSensorName(bins);
      base.range_resolution_m = boreasRangeResolution_m(bins, first_stamp_us);
      base.range_offset_m = kBoreasRangeOffset_m;
      base.spin = SpinDirection::kClockwise;
      base.flag_is_valid = false;
      break;
    case DatasetKind::kMulran:
      base.range_resolution_m = kMulranResolution_m;
      base.range_offset_m = 0;
      base.spin = SpinDirection::kCounterClockwise;
      base.sensor = "CIR204-H";
      break;
    case DatasetKind::kRadiate:
      base.range_resolution_m = kRadiateResolution_m;
      base.range_offset_m = 0;
      base.spin = SpinDirection::kClockwise;
      base.sensor = "CTS350-X";
      break;
    case DatasetKind::kAuto:
    case DatasetKind::kBag:
      break;
  }
  return base;
}

bool isBagPath(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_regular_file(p, ec)) return hasExtension(p, ".bag") || hasExtension(p, ".db3");
  return fs::is_directory(p, ec) && db3Files(p).size() == 1;
}

std::unique_ptr<ScanSequence> openBag(const std::string& path, const BagOptions& options) {
  std::error_code ec;
  std::string file = path;
  if (fs::is_directory(path, ec)) {
    const auto found = db3Files(path);
    if (found.size() != 1)
      throw Error(path, found.empty() ? "folder holds no .db3 file (not a ROS 2 bag)"
                                      : "folder holds " + std::to_string(found.size()) +
                                            " .db3 files; split bags are not read");
    file = found.front().string();
  } else if (!fs::is_regular_file(path, ec)) {
    throw Error(path, "no such bag file");
  } else if (!hasExtension(path, ".bag") && !hasExtension(path, ".db3")) {
    throw Error(path, "not a bag (expected a ROS 1 .bag or a ROS 2 .db3 file)");
  }
  return std::make_unique<BagSequence>(path, file, options);
}

}  // namespace cfear
