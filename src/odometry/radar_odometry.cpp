#include "cfear/odometry/radar_odometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/motion_compensation.h"
#include "cfear/odometry/config_text.h"

namespace cfear {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

RadarOdometry::RadarOdometry(const OdometryConfig& config)
    : RadarOdometry(config, makeCfearMatcher(config.registration)) {}

RadarOdometry::RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher)
    : config_(config), matcher_(std::move(matcher)) {
  if (!matcher_) throw Error("", "RadarOdometry needs a scan matcher");
  validateConfig(config_);
}

ScanReport RadarOdometry::process(const PolarScan& scan) {
  const auto t0 = Clock::now();
  ScanReport report = processTimed(scan);
  report.process_ms = msSince(t0);
  return report;
}

ScanReport RadarOdometry::processTimed(const PolarScan& scan) {
  ScanReport report;
  report.timestamp_us = scan.timestamp_us;
  if (!trajectory_.empty() && scan.timestamp_us <= trajectory_.back().timestamp_us)
    throw Error(scan.name, "scan timestamp " + std::to_string(scan.timestamp_us) +
                               " does not increase (previous " +
                               std::to_string(trajectory_.back().timestamp_us) + ")");
  const double dt =
      trajectory_.empty() ? 0.0 : 1e-6 * (scan.timestamp_us - trajectory_.back().timestamp_us);

  // Step 1: the k-strongest bins of every azimuth as points.
  auto t0 = Clock::now();
  kStrongestPoints(scan, config_.filter, points_, filter_scratch_);
  report.points = static_cast<int>(points_.size());
  report.filter_ms = msSince(t0);

  // Step 2: the previous motion, scaled to one sweep, undistorts the scan to mid-sweep.
  t0 = Clock::now();
  if (config_.motion_compensation)
    compensateMotion(points_, velocity_.scaled(scan.sweepDuration_s()), scan.sweepDuration_s());
  report.compensation_ms = msSince(t0);

  // Step 3: surface points, if the registration uses them.
  t0 = Clock::now();
  features_.clear();
  if (matcher_->usesSurfacePoints()) extractor_.extract(points_, config_.features, features_);
  report.features = static_cast<int>(features_.size());
  report.features_ms = msSince(t0);
  MatcherScan current{points_, features_, scan.timestamp_us, {}};
  peaks_made_ = false;
  if (matcher_->usesPeaks() && config_.slide_points.peaks_per_azimuth > 0)
    current.peaks = [this, &scan]() -> const RadarPoints& { return peaksOf(scan); };

  if (trajectory_.empty()) {  // the first scan is a keyframe at identity
    report.pose = Se2::identity();
    report.keyframe = true;
    report.reason = StopReason::kConverged;
    t0 = Clock::now();
    matcher_->addKeyframe(current, report.pose);
    report.keyframe_ms = msSince(t0);
    last_keyframe_ = report.pose;
    trajectory_.push_back({scan.timestamp_us, Eigen::Matrix4d::Identity()});
    addToMap(report.pose);
    return report;
  }

  // Steps 4-5: registration from the constant-velocity guess, and a plausibility check
  // that works.
  const Se2 previous = last_pose_;
  // After a weakly constrained scan the last step may hold that scan's error along the weak
  // direction; the mean of the last steps the scene fixed is the steadier speed then. Its
  // turn rate stays the last step's: a weak scene still fixes the heading.
  Se2 motion = velocity_;
  if (last_weak_ && evidenced_.count() > 0) {
    const Se2 mean = evidenced_.mean();
    motion = {mean.x_m, mean.y_m, velocity_.yaw_rad};
  }
  const Se2 guess = previous * motion.scaled(dt);
  report.guess = guess;
  t0 = Clock::now();
  const MatchResult r = matcher_->match(current, guess);
  report.registration_ms = msSince(t0);
  report.reason = r.reason;
  report.outer_iterations = r.outer_iterations;
  report.inner_iterations = r.inner_iterations;
  report.correspondences = r.correspondences;
  report.covariance = r.covariance;
  Se2 pose = guess;
  bool implausible = false;
  if (r.converged) {
    pose = r.pose;
    const Se2 step = between(previous, pose);
    const double speed = std::hypot(step.x_m, step.y_m) / dt;
    const double accel = std::abs(speed - last_speed_mps_) / dt;
    if (!(speed <= config_.max_speed_mps) || !(accel <= config_.max_acceleration_mps2)) {
      pose = guess;
      report.fallback = true;
      implausible = true;
    }
  } else {
    report.fallback = true;
    // A degenerate scene (a tunnel) still fixes yaw and the cross-track position: keep
    // those and take only the unconstrained direction from the guess.
    if (r.constrained_pose) pose = *r.constrained_pose;
  }
  report.pose = pose;
  const double own_confidence = report.fallback ? 0.0 : r.confidence;
  report.confidence = std::min(own_confidence, last_confidence_);
  last_confidence_ = own_confidence;
  const Se2 step = between(previous, pose);
  velocity_ = step.scaled(1.0 / dt);
  last_speed_mps_ = std::hypot(step.x_m, step.y_m) / dt;
  last_weak_ = r.weak;
  if (!report.fallback && !r.guessed_along) evidenced_.add(velocity_);
  trajectory_.push_back({scan.timestamp_us, pose.matrix()});
  last_pose_ = pose;

  // Step 6: keyframes far enough from the last one join the FIFO. A degenerate scan (a
  // tunnel) still joins: its pose is right in every direction the scene constrains, and
  // without new keyframes the map would be left behind. Not one whose (slid) result was
  // implausible: its pose is the guess, which nothing in the scan confirmed.
  const Se2 from_keyframe = between(last_keyframe_, pose);
  const bool usable =
      !report.fallback || (report.reason == StopReason::kDegenerate && !implausible);
  if (usable && (std::hypot(from_keyframe.x_m, from_keyframe.y_m) > config_.keyframe_distance_m ||
                 std::abs(from_keyframe.yaw_rad) > config_.keyframe_angle_deg * M_PI / 180.0)) {
    t0 = Clock::now();
    matcher_->addKeyframe(current, pose);
    if (static_cast<int>(matcher_->keyframeCount()) > config_.max_keyframes)
      matcher_->removeOldestKeyframe();
    report.keyframe_ms = msSince(t0);
    last_keyframe_ = pose;
    report.keyframe = true;
    addToMap(pose);
  }
  return report;
}

const RadarPoints& RadarOdometry::peaksOf(const PolarScan& scan) {
  if (peaks_made_) return peaks_;
  AzimuthPeakParams params = config_.slide_points;  // the filter's threshold and near range
  params.z_min = config_.filter.z_min;
  params.min_distance_m = config_.filter.min_distance_m;
  azimuthPeaks(scan, params, peaks_, peak_scratch_);
  // The same motion compensation as the scan's k-strongest points (step 2).
  if (config_.motion_compensation)
    compensateMotion(peaks_, velocity_.scaled(scan.sweepDuration_s()), scan.sweepDuration_s());
  peaks_made_ = true;
  return peaks_;
}

void RadarOdometry::addToMap(const Se2& pose) {
  if (!keyframe_sink_ && !keep_keyframe_map_) return;
  const Eigen::Matrix2d R = pose.rotation();
  const Eigen::Vector2d t = pose.translation();
  new_keyframe_.clear();
  for (SurfaceFeature f : features_) {
    f.mean = R * f.mean + t;
    f.normal = R * f.normal;
    f.covariance = R * f.covariance * R.transpose();
    new_keyframe_.push_back(f);
  }
  if (keyframe_sink_) keyframe_sink_(new_keyframe_);
  if (keep_keyframe_map_)
    keyframe_map_.insert(keyframe_map_.end(), new_keyframe_.begin(), new_keyframe_.end());
}

}  // namespace cfear
