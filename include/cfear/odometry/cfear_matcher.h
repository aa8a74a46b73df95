#pragma once
// CFEAR's registration as the odometry's ScanMatcher (docs/method.md, steps 4 and 6): the
// keyframe FIFO as cfear::Keyframe objects (surface points, fixed pose, hash grid), and each
// scan registered to all of them with registerToKeyframes.
#include <deque>
#include <memory>

#include "cfear/odometry/scan_matcher.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/registration_scratch.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "cfear/registration/slide_along.h"
#include "cfear/registration/weak_slide.h"

namespace cfear {

// A slide's peak this clear (slide_along.h, prominence) makes a weak scan as trusted as a
// well-constrained one; the confidence falls in proportion below it.
constexpr double kTrustedSlideProminence = 0.4;
// A weak scan whose position along its weak direction is the guess's.
constexpr double kGuessedConfidence = 0.2;
// The confidence of a registration (1 unless weak) and of its slide (MatchResult::confidence).
double weakConfidence(bool weak, const SlideResult& slide);

class CfearMatcher : public ScanMatcher {
 public:
  explicit CfearMatcher(const RegistrationParams& params)
      : params_(params), slide_(slideParamsOf(params)) {}
  std::string name() const override { return "cfear"; }
  bool usesSurfacePoints() const override { return true; }
  bool usesPeaks() const override { return params_.slide_along_points; }
  std::size_t keyframeCount() const override { return keyframes_.size(); }
  MatchResult match(const MatcherScan& scan, const Se2& guess) override;
  // The registration behind the last match().
  const RegistrationResult& lastResult() const { return result_; }
  // Called after each outer iteration of every registration with the estimate and the
  // correspondences (their keyframe index counts the keyframes that have surface points, in
  // keyframes() order), while keyframes() are the ones registered to: for diagnoses and
  // figures of what a registration matched.
  void setIterationCallback(IterationCallback callback) { callback_ = std::move(callback); }
  // The slide behind the last match(), if it ran (weakly constrained scans).
  const SlideResult& lastSlide() const { return slide_result_; }
  const std::deque<std::unique_ptr<Keyframe>>& keyframes() const { return keyframes_; }

 protected:
  void storeKeyframe(const MatcherScan& scan, const Se2& pose) override;
  void dropOldestKeyframe() override;

 private:
  // A recent keyframe's points for the slide (slide_along.h): its peaks (or k-strongest
  // points), pose, and their field, drawn only when a weak scan first needs it.
  struct SlideKeyframe {
    RadarPoints points;
    Se2 pose;
    PointField field;
    bool drawn = false;
  };
  RegistrationParams params_;
  std::deque<std::unique_ptr<Keyframe>> keyframes_;
  std::unique_ptr<Keyframe> spare_;  // the last keyframe to leave, rebuilt by the next add
  std::vector<KeyframeView> views_;
  RegistrationScratch scratch_;
  RegistrationResult result_;
  IterationCallback callback_;
  // The newest slide_keyframes keyframes as a ring: slide_keyframes_[newest_slide_] is the
  // newest, the one before it (cyclically) the next older; a new one takes the oldest's
  // buffers.
  std::vector<SlideKeyframe> slide_keyframes_;
  std::size_t newest_slide_ = 0;
  std::vector<SlideTarget> slide_targets_;
  SlideParams slide_;
  SlideScratch slide_scratch_;
  // Registrations so far, and the last weak one's count: keyframes keep their slide points
  // within kWeakMemory registrations (5 s at 4 Hz) of a weak scan.
  static constexpr std::size_t kWeakMemory = 20;
  std::size_t matches_ = 0, last_weak_ = 0;
  bool weak_seen_ = false;
  SlideResult slide_result_;
};

}  // namespace cfear
