#include "cfear/radar_odometry.h"

#include <chrono>
#include <cmath>

#include "cfear/error.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/motion_compensation.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/pcl/scan_matcher.h"

namespace cfear {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Eigen::Matrix4d toMatrix(const Planar& p) { return planarPose(p.x_m, p.y_m, p.yaw_rad); }

// Motion between two poses, expressed in the first one's frame.
Planar between(const Planar& a, const Planar& b) {
  return toPlanar(rigidInverse(toMatrix(a)) * toMatrix(b));
}

Planar scaled(const Planar& m, double f) { return {m.x_m * f, m.y_m * f, m.yaw_rad * f}; }

}  // namespace

struct RadarOdometry::Impl {
  RadarKStrongestFilter<PointRadar> filter;
  GridNormalEstimation<PointRadar> features;
  std::unique_ptr<ScanMatcher> matcher;
  pcl::PointCloud<PointRadar>::Ptr points;
  Planar last_keyframe;
  Planar velocity{0, 0, 0};  // motion per second in the sensor frame, from the last two poses
  double last_speed_mps = 0;
};

RadarOdometry::RadarOdometry(const OdometryConfig& config)
    : RadarOdometry(config, makeCfearMatcher(config.registration)) {}

RadarOdometry::RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher)
    : impl_(std::make_unique<Impl>()), config_(config) {
  if (!matcher) throw Error("", "RadarOdometry needs a scan matcher");
  impl_->filter.setParams(config.filter);
  impl_->features.setParams(config.features);
  impl_->matcher = std::move(matcher);
}

RadarOdometry::~RadarOdometry() = default;

ScanReport RadarOdometry::process(const PolarScan& scan) {
  Impl& s = *impl_;
  ScanReport report;
  report.timestamp_us = scan.timestamp_us;
  if (!trajectory_.empty() && scan.timestamp_us <= trajectory_.back().timestamp_us)
    throw Error(scan.name, "scan timestamp " + std::to_string(scan.timestamp_us) +
                               " does not increase (previous " +
                               std::to_string(trajectory_.back().timestamp_us) + ")");
  const double dt =
      trajectory_.empty() ? 0.0 : 1e-6 * (scan.timestamp_us - trajectory_.back().timestamp_us);

  auto t0 = Clock::now();
  // A matcher may have kept the last cloud as a keyframe: then this scan needs a fresh one,
  // otherwise the last one (and its capacity) is reused.
  if (!s.points || s.points.use_count() > 1) s.points.reset(new pcl::PointCloud<PointRadar>);
  s.filter.filterScan(scan, *s.points);
  report.points = static_cast<int>(s.points->size());
  report.filter_ms = msSince(t0);

  // Step 2: the previous motion, scaled to one sweep, undistorts the scan to mid-sweep.
  t0 = Clock::now();
  if (config_.motion_compensation)
    compensateMotion(*s.points, scaled(s.velocity, scan.sweepDuration_s()), scan.sweepDuration_s());
  report.compensation_ms = msSince(t0);

  t0 = Clock::now();
  pcl::PointCloud<PointSurface>::Ptr surface(new pcl::PointCloud<PointSurface>);
  last_features_.clear();
  if (s.matcher->usesSurfacePoints()) {
    s.features.setInputCloud(s.points);
    s.features.compute(*surface);
    for (const auto& p : *surface) last_features_.push_back(fromPointSurface(p));
  }
  report.features = static_cast<int>(surface->size());
  report.features_ms = msSince(t0);
  const MatcherScan current{s.points, surface};

  if (trajectory_.empty()) {  // the first scan is a keyframe at identity
    report.pose = {0, 0, 0};
    report.keyframe = true;
    report.reason = StopReason::kConverged;
    s.matcher->addKeyframe(current, report.pose);
    s.last_keyframe = report.pose;
    trajectory_.push_back({scan.timestamp_us, Eigen::Matrix4d::Identity()});
    addToMap(report.pose);
    return report;
  }

  // Step 5: constant-velocity guess, registration, and a plausibility check that works.
  const Planar previous = toPlanar(trajectory_.back().pose);
  const Planar guess = toPlanar(toMatrix(previous) * toMatrix(scaled(s.velocity, dt)));
  t0 = Clock::now();
  const MatchResult r = s.matcher->match(current, guess);
  report.registration_ms = msSince(t0);
  report.reason = r.reason;
  report.outer_iterations = r.outer_iterations;
  report.inner_iterations = r.inner_iterations;
  report.correspondences = r.correspondences;
  Planar pose = guess;
  if (r.converged) {
    pose = r.pose;
    const Planar step = between(previous, pose);
    const double speed = std::hypot(step.x_m, step.y_m) / dt;
    const double accel = std::abs(speed - s.last_speed_mps) / dt;
    if (!(speed <= config_.max_speed_mps) || !(accel <= config_.max_acceleration_mps2)) {
      pose = guess;
      report.fallback = true;
    }
  } else {
    report.fallback = true;
    // A degenerate scene (a tunnel) still fixes yaw and the cross-track position: keep
    // those and take only the unconstrained direction from the guess.
    if (r.constrained_pose) pose = *r.constrained_pose;
  }
  report.pose = pose;
  const Planar step = between(previous, pose);
  s.velocity = scaled(step, 1.0 / dt);
  s.last_speed_mps = std::hypot(step.x_m, step.y_m) / dt;
  trajectory_.push_back({scan.timestamp_us, toMatrix(pose)});

  // Step 6: keyframes far enough from the last one join the FIFO.
  const Planar from_keyframe = between(s.last_keyframe, pose);
  // A degenerate scan (a tunnel) still joins: its pose is right in every direction the scene
  // constrains, and without new keyframes the map would be left behind.
  const bool usable = !report.fallback || report.reason == StopReason::kDegenerate;
  if (usable && (std::hypot(from_keyframe.x_m, from_keyframe.y_m) > config_.keyframe_distance_m ||
                 std::abs(from_keyframe.yaw_rad) > config_.keyframe_angle_deg * M_PI / 180.0)) {
    s.matcher->addKeyframe(current, pose);
    if (static_cast<int>(s.matcher->keyframeCount()) > config_.keyframes)
      s.matcher->removeOldestKeyframe();
    s.last_keyframe = pose;
    report.keyframe = true;
    addToMap(pose);
  }
  return report;
}

void RadarOdometry::addToMap(const Planar& pose) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(pose.yaw_rad).toRotationMatrix();
  const Eigen::Vector2d t(pose.x_m, pose.y_m);
  for (SurfaceFeature f : last_features_) {
    f.mean = R * f.mean + t;
    f.normal = R * f.normal;
    f.covariance = R * f.covariance * R.transpose();
    keyframe_map_.push_back(f);
  }
}

}  // namespace cfear
