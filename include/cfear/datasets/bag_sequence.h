#pragma once
// Radar recordings in ROS bags, read as a ScanSequence:
//   ROS 1: a .bag file (needs a build with Debian's librosbag-storage-dev: haveRos1Bags());
//   ROS 2: a .db3 file (rosbag2's sqlite3 storage), or a ROS 2 bag folder holding one .db3
//          (its metadata.yaml is not needed).
// The scans are sensor_msgs/Image messages on one topic (ros_messages.h says which layouts),
// the ground truth nav_msgs/Odometry messages on another.
//
// The sequence's entries are the scan messages in the bag's time order; their header stamps
// must increase strictly (in whole microseconds: an entry is named by its stamp in us).
// Opening reads and checks every scan message once (about the bag's size in reading) for the
// stamps and the ground-truth times, keeping none of the images; read(i) reads message i
// again. The ground truth is the Odometry pose interpolated at each scan's timestamp
// (mid-sweep, groundTruthAtScans), relative to the first scan's; a bag without the
// ground-truth topic has none. Errors are one line naming the bag and, for one message, the
// topic and the message's index (from 0, in the order above).
#include <memory>
#include <string>

#include "cfear/datasets/ros_messages.h"
#include "cfear/datasets/scan_sequence.h"

namespace cfear {

struct BagOptions {
  std::string scan_topic = "/Navtech/Polar";  // sensor_msgs/Image (the original CFEAR's)
  std::string gt_topic = "/gt";               // nav_msgs/Odometry; absent: no ground truth
  BagScanOptions scan;                        // what the images do not say
  bool load_ground_truth = true;              // false: ignore the ground-truth topic
  // Whose radar recorded the bag: kOxford, kBoreas, kMulran or kRadiate set `scan`'s range
  // resolution, offset, spin, sensor and validity flag as that dataset's reader does (Boreas:
  // by the image width and the first scan's date), and the sequence's kind() is then that
  // dataset, so presets follow it as for its folders. kAuto (or kBag): `scan` as given, kind()
  // kBag.
  DatasetKind sensor = DatasetKind::kAuto;
  double range_resolution_m = 0;  // > 0 replaces the resolution, after `sensor`
};

// What a dataset's reader sets for a scan of `bins` range bins whose first azimuth is at
// `first_stamp_us` (the Boreas resolution changed on 2021-09-21), for BagOptions::sensor.
BagScanOptions sensorScanOptions(DatasetKind dataset, int bins, std::int64_t first_stamp_us,
                                 BagScanOptions base = {});

// A .bag or .db3 file, or a folder holding exactly one .db3 file (a ROS 2 bag folder).
bool isBagPath(const std::string& path);

// Throws cfear::Error for a path that is no bag, a bag that cannot be read (truncated,
// corrupt, another storage format), a missing scan topic (saying which topics the bag has),
// a topic of another message type, a message that does not decode or whose stamp does not
// increase, a ground truth that does not cover every scan (ros_messages.h).
std::unique_ptr<ScanSequence> openBag(const std::string& path, const BagOptions& options = {});

// Whether this build reads and writes ROS 1 bags (else every .bag gives one cfear::Error
// saying so).
bool haveRos1Bags();

}  // namespace cfear
