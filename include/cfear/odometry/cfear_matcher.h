#pragma once
// CFEAR's registration as the odometry's ScanMatcher (docs/method.md, steps 4 and 6): the
// keyframe FIFO as cfear::Keyframe objects (surface points, fixed pose, hash grid), and each
// scan registered to all of them with registerToKeyframes.
#include <deque>
#include <memory>

#include "cfear/odometry/scan_matcher.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "cfear/registration/slide_along.h"

namespace cfear {

class CfearMatcher : public ScanMatcher {
 public:
  explicit CfearMatcher(const RegistrationParams& params) : params_(params) {
    slide_.min_prominence = params.slide_min_prominence;
  }
  std::string name() const override { return "cfear"; }
  bool usesSurfacePoints() const override { return true; }
  void addKeyframe(const MatcherScan& scan, const Se2& pose) override;
  void removeOldestKeyframe() override;
  std::size_t keyframeCount() const override { return keyframes_.size(); }
  MatchResult match(const MatcherScan& scan, const Se2& guess) override;
  // The registration behind the last match().
  const RegistrationResult& lastResult() const { return result_; }
  const std::deque<std::unique_ptr<Keyframe>>& keyframes() const { return keyframes_; }

 private:
  RegistrationParams params_;
  std::deque<std::unique_ptr<Keyframe>> keyframes_;
  std::unique_ptr<Keyframe> spare_;  // the last keyframe to leave, rebuilt by the next add
  std::vector<KeyframeView> views_;
  RegistrationScratch scratch_;
  RegistrationResult result_;
  // The newest keyframe's k-strongest points, for degenerate scans (slide_along.h); the
  // bitmap is drawn only when a degenerate scan first needs it.
  RadarPoints newest_points_;
  Se2 newest_pose_;
  PointOccupancy newest_occupancy_;
  bool occupancy_stale_ = true;
  std::vector<SlideTarget> slide_targets_;
  SlideParams slide_;
};

}  // namespace cfear
