// CFEAR's registration as the odometry's ScanMatcher: a thin shell over
// PointToDistributionRegistration, which keeps the keyframes and their hash grids.
#include "cfear/pcl/point_to_distribution_registration.h"
#include "cfear/pcl/scan_matcher.h"

namespace cfear {

namespace {

class CfearMatcher : public ScanMatcher {
 public:
  explicit CfearMatcher(const RegistrationParams& params) {
    registration_.setRegistrationParams(params);
  }
  std::string name() const override { return "cfear"; }
  bool usesSurfacePoints() const override { return true; }

  void addKeyframe(const MatcherScan& scan, const Planar& pose) override {
    registration_.addKeyframe(scan.surface,
                              planarPose(pose.x_m, pose.y_m, pose.yaw_rad).cast<float>());
  }
  void removeOldestKeyframe() override { registration_.removeOldestKeyframe(); }
  std::size_t keyframeCount() const override { return registration_.getNumberOfKeyframes(); }

  MatchResult match(const MatcherScan& scan, const Planar& guess) override {
    registration_.setInputSource(scan.surface);
    pcl::PointCloud<PointSurface> aligned;
    registration_.align(aligned, planarPose(guess.x_m, guess.y_m, guess.yaw_rad).cast<float>());
    const RegistrationResult& r = registration_.getResult();
    MatchResult out;
    out.converged = registration_.hasConverged();
    out.pose =
        out.converged ? toPlanar(registration_.getFinalTransformation().cast<double>()) : guess;
    out.reason = r.reason;
    if (r.reason == StopReason::kDegenerate) out.constrained_pose = r.constrained_pose;
    out.outer_iterations = r.outer_iterations;
    out.inner_iterations = r.inner_iterations;
    out.correspondences = r.correspondences;
    return out;
  }

 private:
  PointToDistributionRegistration<PointSurface, PointSurface> registration_;
};

}  // namespace

std::unique_ptr<ScanMatcher> makeCfearMatcher(const RegistrationParams& params) {
  return std::make_unique<CfearMatcher>(params);
}

}  // namespace cfear
