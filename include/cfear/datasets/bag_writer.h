#pragma once
// Writes ROS bags (the format follows the file's extension: .bag ROS 1, .db3 ROS 2) atomically:
// everything goes to a temporary file beside the destination, renamed onto it by commit(), so
// a failed or interrupted write leaves no bag (cfear/io/atomic_file.h).
#include <cstdint>
#include <memory>
#include <string>

#include "cfear/datasets/ros_messages.h"
#include "cfear/datasets/scan_sequence.h"

namespace cfear {

class BagWriter {
 public:
  // Throws cfear::Error for another extension, a build without ROS 1 support (.bag), or a
  // destination that cannot be written.
  explicit BagWriter(const std::string& path);
  ~BagWriter();  // discards the bag unless commit() succeeded
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // `time_ns` is the record time (when a recorder received the message; bags are ordered by
  // it), independent of the message's header stamp. ROS 1 holds record times from 1 ns and
  // stamps from 0 to 2^32 s after 1970, ROS 2 stamps from -2^31 s to 2^31 s (its record
  // times are any int64 ns); outside that, cfear::Error naming the bag.
  void writeImage(const std::string& topic, std::int64_t time_ns, const ImageMessage& image);
  void writeOdometry(const std::string& topic, std::int64_t time_ns,
                     const OdometryMessage& odometry);
  // tf2_msgs/TFMessage (for /tf) holding one transform: the odometry's header, child frame
  // and pose.
  void writeTransform(const std::string& topic, std::int64_t time_ns,
                      const OdometryMessage& odometry);
  void commit();
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct BagWriteOptions {
  std::string scan_topic = "/Navtech/Polar";
  std::string gt_topic = "/gt";
  std::string world_frame = kWorldFrameId;  // frame_id of the ground truth
  std::string radar_frame = kRadarFrameId;  // the ground truth's child frame
};

// Every scan of `sequence` as a sensor_msgs/Image in the Oxford layout (imageFromPolarScan:
// header stamp and record time = the first azimuth's time, as Oxford names its scans, so a
// bag made from an Oxford folder has the folder's scan names), and its ground truth, if it
// has one, as nav_msgs/Odometry stamped and recorded at each scan's timestamp (mid-sweep),
// T_first_scan in world_frame. openBag with the same topics reads back the same scans
// (every field, for a sequence with the Oxford defaults of BagScanOptions) and ground truth.
// The path's extension must be .db3 (writeRos2Bag) or .bag (writeRos1Bag).
void writeRos2Bag(const std::string& path, const ScanSequence& sequence,
                  const BagWriteOptions& options = {});
void writeRos1Bag(const std::string& path, const ScanSequence& sequence,
                  const BagWriteOptions& options = {});

// An odometry estimate for ROS tools (rviz, rqt_bag, evo): each pose as nav_msgs/Odometry on
// odometry_topic and as a tf2_msgs/TFMessage world_frame -> radar_frame on tf_topic, stamped
// and recorded at the pose's timestamp. Format by extension (.bag or .db3).
struct EstimateBagOptions {
  std::string odometry_topic = "/cfear/odometry";
  std::string tf_topic = "/tf";
  std::string world_frame = kWorldFrameId;
  std::string radar_frame = kRadarFrameId;
};
void writeEstimateBag(const std::string& path, const Trajectory& estimate,
                      const EstimateBagOptions& options = {});

}  // namespace cfear
