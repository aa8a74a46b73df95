#include "cfear/odometry/cfear_matcher.h"

namespace cfear {

void CfearMatcher::addKeyframe(const MatcherScan& scan, const Se2& pose) {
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
