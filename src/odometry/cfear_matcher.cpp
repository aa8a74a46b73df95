#include "cfear/odometry/cfear_matcher.h"

namespace cfear {

void CfearMatcher::addKeyframe(const MatcherScan& scan, const Se2& pose) {
  if (params_.slide_along_points) {
    // Room for a quarter more than now when it must grow, so that the copy stops allocating
    // once warm (tests/odometry/test_no_allocation.cpp).
    if (newest_points_.capacity() < scan.points.size())
      newest_points_.reserve(scan.points.size() + scan.points.size() / 4);
    newest_points_.assign(scan.points.begin(), scan.points.end());
    newest_pose_ = pose;
    occupancy_stale_ = true;
  }
  if (spare_) {
    spare_->rebuild(scan.features, pose, params_);
    keyframes_.push_back(std::move(spare_));
  } else {
    keyframes_.push_back(std::make_unique<Keyframe>(scan.features, pose, params_));
  }
}

void CfearMatcher::removeOldestKeyframe() {
  if (keyframes_.empty()) return;
  spare_ = std::move(keyframes_.front());
  keyframes_.pop_front();
}

MatchResult CfearMatcher::match(const MatcherScan& scan, const Se2& guess) {
  MatchResult out;
  out.pose = guess;
  result_ = RegistrationResult();
  result_.pose = guess;
  views_.clear();
  std::size_t target_features = 0;
  for (const auto& kf : keyframes_) {
    target_features += kf->features().size();
    if (!kf->features().empty()) views_.push_back(kf->view());
  }
  if (scan.features.empty() || target_features == 0) {
    result_.reason = StopReason::kInvalidInput;
  } else {
    result_ = registerToKeyframes(scan.features, views_, guess, params_, scratch_);
    if (result_.converged) out.pose = result_.pose;
    const bool degenerate = result_.reason == StopReason::kDegenerate;
    const bool weak =
        degenerate || (result_.converged && result_.normal_spread < params_.slide_max_spread);
    if (weak && params_.slide_along_points && !newest_points_.empty()) {
      // Against the newest keyframe only: summing the oldest in too (static structure agrees
      // on both, traffic does not) blurred the peaks on the simulated highway.
      if (occupancy_stale_) newest_occupancy_.build(newest_points_, slide_);
      occupancy_stale_ = false;
      slide_targets_.assign(1, {&newest_occupancy_, newest_pose_});
      const Se2 start = degenerate ? result_.constrained_pose : result_.pose;
      const SlideResult slid =
          slideAlong(scan.points, slide_targets_, start, result_.weak_direction, slide_);
      if (slid.found) {
        const Eigen::Vector2d t = start.translation() + slid.shift_m * result_.weak_direction;
        result_.pose = {t.x(), t.y(), start.yaw_rad};
        result_.converged = true;
        out.pose = result_.pose;
      }
    }
  }
  out.converged = result_.converged;
  out.reason = result_.reason;
  if (result_.reason == StopReason::kDegenerate) out.constrained_pose = result_.constrained_pose;
  out.outer_iterations = result_.outer_iterations;
  out.inner_iterations = result_.inner_iterations;
  out.correspondences = result_.correspondences;
  out.covariance = result_.covariance;
  return out;
}

std::unique_ptr<ScanMatcher> makeCfearMatcher(const RegistrationParams& params) {
  return std::make_unique<CfearMatcher>(params);
}

}  // namespace cfear
