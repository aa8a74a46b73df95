#include "cfear/odometry/radar_odometry.h"

#include <algorithm>
#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/motion_compensation.h"
#include "cfear/odometry/config_text.h"
#include "odometry/stage_timer.h"

namespace cfear {

using detail::StageTimer;

RadarOdometry::RadarOdometry(const OdometryConfig& config)
    : RadarOdometry(config, makeCfearMatcher(config.registration)) {}

RadarOdometry::RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher)
    : config_(config), matcher_(std::move(matcher)) {
  if (!matcher_) throw Error("", "RadarOdometry needs a scan matcher");
  validateConfig(config_);
  matcher_->setKeyframeCapacity(static_cast<std::size_t>(config_.max_keyframes));
}

ScanReport RadarOdometry::process(const PolarScan& scan) {
  ScanReport report;
  {
    const StageTimer timer(report.process_ms);
    processSteps(scan, report);
  }
  return report;
}

void RadarOdometry::processSteps(const PolarScan& scan, ScanReport& report) {
  report.timestamp_us = scan.timestamp_us;
  const double dt = secondsSincePrevious(scan);
  filterStrongest(scan, report);   // step 1
  compensateMotion(scan, report);  // step 2
  extractSurfacePoints(report);    // step 3
  const MatcherScan current = matcherScanOf(scan);
  if (trajectory_.empty()) {
    startAtIdentity(current, report);
    return;
  }
  const Se2 previous = last_pose_;
  const Se2 guess = constantVelocityGuess(previous, dt);
  const MatchResult match = registerScan(current, guess, report);  // step 4
  bool implausible = false;
  report.pose = acceptOrFallBack(match, previous, guess, dt, report, implausible);  // step 5
  advance(match, previous, dt, report);
  if (shouldBecomeKeyframe(report, implausible)) addKeyframe(current, report);  // step 6
}

double RadarOdometry::secondsSincePrevious(const PolarScan& scan) const {
  if (trajectory_.empty()) return 0.0;
  if (scan.timestamp_us <= trajectory_.back().timestamp_us)
    throw Error(scan.name, "scan timestamp " + std::to_string(scan.timestamp_us) +
                               " does not increase (previous " +
                               std::to_string(trajectory_.back().timestamp_us) + ")");
  return 1e-6 * (scan.timestamp_us - trajectory_.back().timestamp_us);
}

// Step 1: the k-strongest bins of every azimuth as points.
void RadarOdometry::filterStrongest(const PolarScan& scan, ScanReport& report) {
  const StageTimer timer(report.filter_ms);
  kStrongestPoints(scan, config_.filter, points_, filter_scratch_);
  report.points = static_cast<int>(points_.size());
}

// Step 2: the previous motion, scaled to one sweep, undistorts the scan to mid-sweep.
void RadarOdometry::compensateMotion(const PolarScan& scan, ScanReport& report) {
  const StageTimer timer(report.compensation_ms);
  if (config_.motion_compensation)
    cfear::compensateMotion(points_, velocity_.scaled(scan.sweepDuration_s()),
                            scan.sweepDuration_s());
}

// Step 3: surface points, if the registration uses them.
void RadarOdometry::extractSurfacePoints(ScanReport& report) {
  const StageTimer timer(report.features_ms);
  features_.clear();
  if (matcher_->usesSurfacePoints()) extractor_.extract(points_, config_.features, features_);
  report.features = static_cast<int>(features_.size());
}

MatcherScan RadarOdometry::matcherScanOf(const PolarScan& scan) {
  MatcherScan current{points_, features_, scan.timestamp_us, {}};
  peaks_made_ = false;
  if (matcher_->usesPeaks() && config_.slide_points.peaks_per_azimuth > 0)
    current.peaks = [this, &scan]() -> const RadarPoints& { return peaksOf(scan); };
  return current;
}

// The first scan is a keyframe at identity.
void RadarOdometry::startAtIdentity(const MatcherScan& current, ScanReport& report) {
  report.pose = Se2::identity();
  report.keyframe = true;
  report.reason = StopReason::kConverged;
  {
    const StageTimer timer(report.keyframe_ms);
    matcher_->addKeyframe(current, report.pose);
  }
  last_keyframe_ = report.pose;
  trajectory_.push_back({current.timestamp_us, Eigen::Matrix4d::Identity()});
  addToMap(report.pose);
}

// After a weakly constrained scan the last step may hold that scan's error along the weak
// direction; the mean of the last steps the scene fixed is the steadier speed then. Its turn
// rate stays the last step's: a weak scene still fixes the heading.
Se2 RadarOdometry::constantVelocityGuess(const Se2& previous, double dt) const {
  Se2 motion = velocity_;
  if (last_weak_ && evidenced_.count() > 0) {
    const Se2 mean = evidenced_.mean();
    motion = {mean.x_m, mean.y_m, velocity_.yaw_rad};
  }
  return previous * motion.scaled(dt);
}

// Step 4: registration to the keyframes from the guess.
MatchResult RadarOdometry::registerScan(const MatcherScan& current, const Se2& guess,
                                        ScanReport& report) {
  report.guess = guess;
  MatchResult r;
  {
    const StageTimer timer(report.registration_ms);
    r = matcher_->match(current, guess);
  }
  report.reason = r.reason;
  report.outer_iterations = r.outer_iterations;
  report.inner_iterations = r.inner_iterations;
  report.correspondences = r.correspondences;
  report.covariance = r.covariance;
  return r;
}

bool RadarOdometry::isPlausible(const Se2& previous, const Se2& pose, double dt) const {
  const Se2 step = between(previous, pose);
  const double speed = std::hypot(step.x_m, step.y_m) / dt;
  const double accel = std::abs(speed - last_speed_mps_) / dt;
  return speed <= config_.max_speed_mps && accel <= config_.max_acceleration_mps2;  // NaN: no
}

// Step 5: a plausibility check that really falls back to the guess.
Se2 RadarOdometry::acceptOrFallBack(const MatchResult& r, const Se2& previous, const Se2& guess,
                                    double dt, ScanReport& report, bool& implausible) const {
  if (r.converged) {
    if (isPlausible(previous, r.pose, dt)) return r.pose;
    report.fallback = true;
    implausible = true;
    return guess;
  }
  report.fallback = true;
  // A degenerate scene (a tunnel) still fixes yaw and the cross-track position: keep those and
  // take only the unconstrained direction from the guess.
  return r.constrained_pose ? *r.constrained_pose : guess;
}

// The scan's confidence, the motion for the next guess, and the trajectory.
void RadarOdometry::advance(const MatchResult& r, const Se2& previous, double dt,
                            ScanReport& report) {
  const Se2& pose = report.pose;
  const double own_confidence = report.fallback ? 0.0 : r.confidence;
  report.confidence = std::min(own_confidence, last_confidence_);
  last_confidence_ = own_confidence;
  const Se2 step = between(previous, pose);
  velocity_ = step.scaled(1.0 / dt);
  last_speed_mps_ = std::hypot(step.x_m, step.y_m) / dt;
  last_weak_ = r.weak;
  if (!report.fallback && !r.guessed_along) evidenced_.add(velocity_);
  trajectory_.push_back({report.timestamp_us, pose.matrix()});
  last_pose_ = pose;
}

// Step 6: keyframes far enough from the last one join the FIFO. A degenerate scan (a tunnel)
// still joins: its pose is right in every direction the scene constrains, and without new
// keyframes the map would be left behind. Not one whose (slid) result was implausible: its pose
// is the guess, which nothing in the scan confirmed.
bool RadarOdometry::shouldBecomeKeyframe(const ScanReport& report, bool implausible) const {
  const bool usable =
      !report.fallback || (report.reason == StopReason::kDegenerate && !implausible);
  if (!usable) return false;
  const Se2 from_keyframe = between(last_keyframe_, report.pose);
  return std::hypot(from_keyframe.x_m, from_keyframe.y_m) > config_.keyframe_distance_m ||
         std::abs(from_keyframe.yaw_rad) > radiansFromDegrees(config_.keyframe_angle_deg);
}

void RadarOdometry::addKeyframe(const MatcherScan& current, ScanReport& report) {
  {
    const StageTimer timer(report.keyframe_ms);
    matcher_->addKeyframe(current, report.pose);  // the matcher keeps at most max_keyframes
  }
  last_keyframe_ = report.pose;
  report.keyframe = true;
  addToMap(report.pose);
}

const RadarPoints& RadarOdometry::peaksOf(const PolarScan& scan) {
  if (peaks_made_) return peaks_;
  AzimuthPeakParams params = config_.slide_points;  // the filter's threshold and near range
  params.z_min = config_.filter.z_min;
  params.min_distance_m = config_.filter.min_distance_m;
  azimuthPeaks(scan, params, peaks_, peak_scratch_);
  // The same motion compensation as the scan's k-strongest points (step 2).
  if (config_.motion_compensation)
    cfear::compensateMotion(peaks_, velocity_.scaled(scan.sweepDuration_s()),
                            scan.sweepDuration_s());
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
