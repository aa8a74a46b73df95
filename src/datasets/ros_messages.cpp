#include "cfear/datasets/ros_messages.h"

#include <algorithm>
#include <cmath>

#include "cfear/angles.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/error.h"

namespace cfear {

namespace {

constexpr double kMaxRotation_hz = 1000.0;

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// The plain layout: rows of range bins and nothing else (see ros_messages.h for what is
// assumed about angles and times).
PolarScan plainScan(const ImageMessage& image, const BagScanOptions& options) {
  PolarScan scan;
  scan.num_azimuths = static_cast<int>(image.height);
  scan.num_bins = static_cast<int>(image.width);
  scan.intensity.resize(static_cast<std::size_t>(image.height) * image.width);
  for (std::uint32_t a = 0; a < image.height; ++a)
    std::copy_n(image.data.data() + static_cast<std::size_t>(a) * image.step, image.width,
                scan.row(static_cast<int>(a)));
  const double sweep_us = 1e6 / options.rotation_hz;
  std::vector<std::int64_t> offset_us(image.height);
  for (std::uint32_t a = 0; a < image.height; ++a) {
    offset_us[a] = std::llround(sweep_us * a / image.height);
    scan.azimuth_rad.push_back(kTwoPi * a / image.height);
  }
  // Shifting every row by a whole number of microseconds shifts the mid-sweep by as much, so
  // the header stamp becomes exactly the scan's timestamp.
  const std::int64_t shift_us = floorDiv(image.stamp_ns, 1000) - midSweepTimestamp(offset_us);
  for (std::int64_t o : offset_us) scan.azimuth_time_us.push_back(o + shift_us);
  scan.valid.assign(image.height, 1);
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

}  // namespace

PolarScan polarScanFromImage(const ImageMessage& image, const BagScanOptions& options,
                             const std::string& where) {
  if (image.encoding != "mono8" && image.encoding != "8UC1")
    throw Error(where, "image encoding is '" + image.encoding +
                           "'; a radar scan is 8-bit gray (mono8 or 8UC1)");
  if (image.height == 0 || image.width == 0)
    throw Error(where, "image is empty (" + std::to_string(image.height) + " x " +
                           std::to_string(image.width) + ")");
  if (image.step < image.width)
    throw Error(where, "image step " + std::to_string(image.step) + " is less than its width " +
                           std::to_string(image.width));
  const std::uint64_t expected = static_cast<std::uint64_t>(image.step) * image.height;
  if (image.data.size() != expected)
    throw Error(where, "image data has " + std::to_string(image.data.size()) +
                           " bytes; step x height is " + std::to_string(expected));
  if (image.height > static_cast<std::uint32_t>(kMaxAzimuths) ||
      image.width > static_cast<std::uint32_t>(kMaxBins + kNavtechMetadataColumns))
    throw Error(where, "image of " + std::to_string(image.height) + " x " +
                           std::to_string(image.width) + " is larger than a radar scan can be");
  if (!(options.rotation_hz >= 1.0 / kMaxSweep_s && options.rotation_hz <= kMaxRotation_hz))
    throw Error(where, "rotation rate " + std::to_string(options.rotation_hz) +
                           " Hz is not within [1/60, 1000] Hz");

  const int width = static_cast<int>(image.width), height = static_cast<int>(image.height);
  PolarScan scan;
  bool decoded = false;
  if (options.layout != ImageLayout::kPlain) {
    try {
      scan = decodeNavtechPixels(image.data.data(), width, height, image.step,
                                 options.flag_is_valid, where);
      decoded = true;
    } catch (const Error&) {
      if (options.layout == ImageLayout::kOxford) throw;  // auto: the metadata are not there
    }
  }
  if (!decoded) {
    if (image.width > static_cast<std::uint32_t>(kMaxBins))
      throw Error(where, "image is " + std::to_string(image.width) +
                             " range bins wide, more than a radar scan has");
    scan = plainScan(image, options);
  }
  scan.range_resolution_m = options.range_resolution_m;
  scan.range_offset_m = options.range_offset_m;
  scan.spin = options.spin;
  scan.sensor = options.sensor;
  scan.name = std::to_string(floorDiv(image.stamp_ns, 1000));
  validatePolarScan(scan, where);
  return scan;
}

ImageMessage imageFromPolarScan(const PolarScan& scan) {
  validatePolarScan(scan, "scan " + scan.name);
  ImageMessage image;
  image.stamp_ns = scan.azimuth_time_us.front() * 1000;  // |t| <= 2^53 us: no overflow
  image.frame_id = kRadarFrameId;
  image.height = static_cast<std::uint32_t>(scan.num_azimuths);
  image.width = static_cast<std::uint32_t>(scan.num_bins + kNavtechMetadataColumns);
  image.encoding = "mono8";
  image.step = image.width;
  image.data.resize(static_cast<std::size_t>(image.step) * image.height);
  encodeNavtechPixels(scan, image.data.data());
  return image;
}

OdometryMessage odometryFromPose(const StampedPose& pose, const std::string& frame_id,
                                 const std::string& child_frame_id) {
  OdometryMessage m;
  m.stamp_ns = pose.timestamp_us * 1000;
  m.frame_id = frame_id;
  m.child_frame_id = child_frame_id;
  for (int i = 0; i < 3; ++i) m.position[i] = pose.pose(i, 3);
  const Eigen::Quaterniond q(Eigen::Matrix3d(pose.pose.topLeftCorner<3, 3>()));
  const Eigen::Quaterniond unit = q.normalized();
  m.orientation[0] = unit.x(), m.orientation[1] = unit.y(), m.orientation[2] = unit.z();
  m.orientation[3] = unit.w();
  return m;
}

Eigen::Matrix4d poseFromOdometry(const OdometryMessage& odometry, const std::string& where) {
  const Eigen::Vector3d p(odometry.position[0], odometry.position[1], odometry.position[2]);
  const Eigen::Quaterniond q(odometry.orientation[3], odometry.orientation[0],
                             odometry.orientation[1], odometry.orientation[2]);
  if (!p.allFinite() || !q.coeffs().allFinite()) throw Error(where, "odometry pose is not finite");
  if (!(q.norm() >= 1e-6))
    throw Error(where, "odometry orientation is not a rotation (quaternion of norm " +
                           std::to_string(q.norm()) + ")");
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
  pose.topRightCorner<3, 1>() = p;
  return pose;
}

Trajectory groundTruthAtScans(const std::vector<OdometryMessage>& odometry,
                              const std::vector<std::int64_t>& scan_timestamps_us,
                              const std::string& where) {
  if (odometry.empty()) throw Error(where, "no ground-truth messages");
  const auto at = [&](std::size_t k) {
    return poseFromOdometry(odometry[k], where + " message " + std::to_string(k));
  };
  Trajectory trajectory;
  for (std::size_t i = 0; i < scan_timestamps_us.size(); ++i) {
    const std::int64_t t_ns = scan_timestamps_us[i] * 1000;
    const auto after =
        std::upper_bound(odometry.begin(), odometry.end(), t_ns,
                         [](std::int64_t t, const OdometryMessage& m) { return t < m.stamp_ns; });
    const std::size_t k = static_cast<std::size_t>(after - odometry.begin());  // first later
    StampedPose pose;
    pose.timestamp_us = scan_timestamps_us[i];
    if (k > 0 && odometry[k - 1].stamp_ns == t_ns) {
      pose.pose = at(k - 1);
    } else if (k == 0 || k == odometry.size()) {
      throw Error(where, "scan " + std::to_string(i) + " at " +
                             std::to_string(scan_timestamps_us[i]) +
                             " us lies outside the ground truth's time span [" +
                             std::to_string(floorDiv(odometry.front().stamp_ns, 1000)) + ", " +
                             std::to_string(floorDiv(odometry.back().stamp_ns, 1000)) + "] us");
    } else {
      const Eigen::Matrix4d a = at(k - 1), b = at(k);
      const double f = static_cast<double>(t_ns - odometry[k - 1].stamp_ns) /
                       static_cast<double>(odometry[k].stamp_ns - odometry[k - 1].stamp_ns);
      const Eigen::Quaterniond qa(Eigen::Matrix3d(a.topLeftCorner<3, 3>()));
      const Eigen::Quaterniond qb(Eigen::Matrix3d(b.topLeftCorner<3, 3>()));
      pose.pose.topLeftCorner<3, 3>() = qa.slerp(f, qb).toRotationMatrix();
      pose.pose.topRightCorner<3, 1>() =
          (1 - f) * a.topRightCorner<3, 1>() + f * b.topRightCorner<3, 1>();
    }
    trajectory.push_back(pose);
  }
  return relativeToFirst(trajectory);
}

}  // namespace cfear
