#include "cfear/odometry/cfear_matcher.h"

#include <algorithm>

namespace cfear {

void CfearMatcher::storeKeyframe(const MatcherScan& scan, const Se2& pose) {
  // A keyframe keeps its points for the slide while the scene is weak or may soon be: the
  // first one (a drive may start in a degenerate scene), and every one within
  // kWeakMemory matches of a weak scan. Elsewhere (a city, the real Oxford scans) no scan is
  // ever weak and the peaks are never extracted.
  const bool keep = keyframes_.empty() || (weak_seen_ && matches_ - last_weak_ <= kWeakMemory);
  if (params_.slide_along_points && keep) {
    const RadarPoints& points = scan.peaks ? scan.peaks() : scan.points;
    const std::size_t ring = static_cast<std::size_t>(params_.slide_keyframes);
    if (slide_keyframes_.size() < ring) {
      slide_keyframes_.emplace_back();
      newest_slide_ = slide_keyframes_.size() - 1;
    } else {
      newest_slide_ = (newest_slide_ + 1) % ring;  // the oldest's buffers
    }
    SlideKeyframe& newest = slide_keyframes_[newest_slide_];
    // Room for a quarter more than now when it must grow, so that the copies stop allocating
    // once warm (tests/odometry/test_no_allocation.cpp).
    if (newest.points.capacity() < points.size())
      newest.points.reserve(points.size() + points.size() / 4);
    newest.points.assign(points.begin(), points.end());
    newest.pose = pose;
    newest.drawn = false;
  }
  if (spare_) {
    spare_->rebuild(scan.features, pose, params_);
    keyframes_.push_back(std::move(spare_));
  } else {
    keyframes_.push_back(std::make_unique<Keyframe>(scan.features, pose, params_));
  }
}

void CfearMatcher::dropOldestKeyframe() {
  if (keyframes_.empty()) return;
  spare_ = std::move(keyframes_.front());
  keyframes_.pop_front();
}

double weakConfidence(bool weak, const SlideResult& slide) {
  if (!weak) return 1.0;
  // Along the weak direction the scan holds either the slide's peak or nothing: a slide is as
  // trustworthy as its peak is clear (measured on the simulated highway and motorway: the
  // wrong slides had prominences of 0.15-0.18, the median of all 0.36).
  if (slide.found) return std::min(1.0, slide.prominence / kTrustedSlideProminence);
  return kGuessedConfidence;
}

MatchResult CfearMatcher::match(const MatcherScan& scan, const Se2& guess) {
  MatchResult out;
  out.pose = guess;
  result_ = RegistrationResult();
  result_.pose = guess;
  slide_result_ = SlideResult();
  views_.clear();
  std::size_t target_features = 0;
  for (const auto& kf : keyframes_) {
    target_features += kf->features().size();
    if (!kf->features().empty()) views_.push_back(kf->view());
  }
  if (scan.features.empty() || target_features == 0) {
    result_.reason = StopReason::kInvalidInput;
  } else {
    result_ = registerToKeyframes(scan.features, views_, guess, params_, scratch_, callback_);
    if (result_.converged) out.pose = result_.pose;
    const bool degenerate = result_.reason == StopReason::kDegenerate;
    const bool weak = isWeak(result_, params_);
    out.weak = weak;
    ++matches_;
    if (weak) {
      weak_seen_ = true;
      last_weak_ = matches_;
    }
    if (weak && params_.slide_along_points && !slide_keyframes_.empty()) {
      // Newest first: the newest decides which points are informative.
      slide_targets_.clear();
      const std::size_t n = slide_keyframes_.size();
      for (std::size_t age = 0; age < n; ++age) {
        SlideKeyframe& kf = slide_keyframes_[(newest_slide_ + n - age) % n];
        if (!kf.drawn) kf.field.build(kf.points, slide_);
        kf.drawn = true;
        slide_targets_.push_back({&kf.field, kf.pose});
      }
      const RadarPoints& points = scan.peaks ? scan.peaks() : scan.points;
      slide_result_ =
          slideWeakRegistration(result_, points, slide_targets_, slide_, slide_scratch_);
      if (slide_result_.found) out.pose = result_.pose;
    }
    out.guessed_along = degenerate && !slide_result_.found;
    out.confidence = weakConfidence(weak, slide_result_);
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
