#pragma once
// The two ROS messages a radar bag holds, as plain structs (no ROS headers: the bag readers
// and writers convert them to and from the wire), and their conversions to cfear's types.
//   sensor_msgs/Image   the polar scan, one row per azimuth
//   nav_msgs/Odometry   a pose: the ground truth (/gt) or cfear's estimate
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"

namespace cfear {

// sensor_msgs/Image (ROS 1 and ROS 2 alike; ROS 1's header.seq is not kept).
struct ImageMessage {
  std::int64_t stamp_ns = 0;  // header.stamp
  std::string frame_id;       // header.frame_id
  std::uint32_t height = 0;   // rows
  std::uint32_t width = 0;    // columns
  std::string encoding;       // "mono8", "8UC1", ...
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // bytes per row, >= width for 8-bit pixels
  std::vector<std::uint8_t> data;
};

// nav_msgs/Odometry: the pose part. Its covariances and twist are written as zeros and
// ignored when read: neither the ground truth nor cfear's estimate has them.
struct OdometryMessage {
  std::int64_t stamp_ns = 0;   // header.stamp
  std::string frame_id;        // header.frame_id: the fixed frame
  std::string child_frame_id;  // the moving frame (the radar)
  double position[3] = {0, 0, 0};
  double orientation[4] = {0, 0, 0, 1};  // quaternion x, y, z, w
};

// The frames cfear writes: the radar's (the Navtech driver's name) and the fixed frame.
inline const char* const kRadarFrameId = "navtech";
inline const char* const kWorldFrameId = "world";

// How a scan is laid out in an image:
//   kOxford: one row per azimuth, 11 metadata columns (int64 LE timestamp in us, uint16 LE
//            encoder count of 5600 per turn, a flag byte) then the range bins, as the Oxford
//            PNGs and the original CFEAR's bags (cfear/datasets/navtech_png.h);
//   kPlain : one row per azimuth, range bins only. Nothing in the image says when or where
//            each row was taken, so azimuth a lies at 2 pi a / height, the rows' times are
//            spread evenly over one sweep at `rotation_hz`, and the header stamp is taken as
//            the middle of the sweep (the scan timestamp convention of polar_scan.h);
//   kAuto  : kOxford if the metadata columns decode to a consistent sweep (encoder counts
//            below 5600 evenly around the circle, timestamps strictly increasing, a sweep of
//            at most 60 s: validatePolarScan accepts it), else kPlain.
enum class ImageLayout { kAuto, kOxford, kPlain };

// What the image does not say about the sensor. The defaults are the Oxford folder reader's
// (a Navtech CTS350-X: 0.0438 m per bin, clockwise, no range offset).
struct BagScanOptions {
  ImageLayout layout = ImageLayout::kAuto;
  double range_resolution_m = kOxfordResolution_m;
  double range_offset_m = 0.0;
  SpinDirection spin = SpinDirection::kClockwise;
  std::string sensor = "CTS350-X";
  // Oxford layout: byte 10 is a validity flag (255 = measured); false: every row counts as
  // measured (Boreas' byte 10 is unused, RAS6's a chirp flag).
  bool flag_is_valid = true;
  double rotation_hz = 1.0 / kNominalSweep_s;  // plain layout only: 4 Hz
};

// Decodes a scan image. The scan's name is the header stamp in whole microseconds (digits).
// Throws cfear::Error naming `where` for an encoding other than mono8 / 8UC1, a step below
// the width, data of another size than step * height, an empty image, options out of range
// (validatePolarScan's limits, a rotation rate not in [1/60, 1000] Hz), a forced Oxford layout
// whose metadata do not decode, or a scan validatePolarScan refuses.
PolarScan polarScanFromImage(const ImageMessage& image, const BagScanOptions& options,
                             const std::string& where);

// The scan in the Oxford layout (mono8, step = width = 11 + bins), header stamp = the first
// azimuth's time (Oxford names a scan by it), frame kRadarFrameId. Encoder counts are
// recomputed from azimuth_rad; byte 10 is 255 for valid rows, 0 otherwise. Throws
// cfear::Error (validatePolarScan) for an inconsistent scan.
ImageMessage imageFromPolarScan(const PolarScan& scan);

// A pose as Odometry: header stamp = timestamp_us, position = the translation, orientation =
// the rotation as a unit quaternion.
OdometryMessage odometryFromPose(const StampedPose& pose, const std::string& frame_id,
                                 const std::string& child_frame_id);
// The 4x4 pose of an Odometry message (the quaternion normalised). Throws cfear::Error naming
// `where` for a non-finite position or orientation or a quaternion of norm below 1e-6.
Eigen::Matrix4d poseFromOdometry(const OdometryMessage& odometry, const std::string& where);

// The ground truth of a bag, one pose per scan as a ScanSequence gives it (T_first_scan,
// stamped with the scans' times). `odometry` is the /gt messages with strictly increasing
// stamps; the pose at a scan's timestamp is interpolated between the two messages around it
// (position linearly, orientation by slerp; a message at exactly that time is taken as it is).
// Throws cfear::Error naming `where` if a scan lies outside the messages' time span, if there
// is no message, or for a pose poseFromOdometry refuses.
Trajectory groundTruthAtScans(const std::vector<OdometryMessage>& odometry,
                              const std::vector<std::int64_t>& scan_timestamps_us,
                              const std::string& where);

}  // namespace cfear
