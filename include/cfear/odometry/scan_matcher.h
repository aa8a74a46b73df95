#pragma once
// The registration step of the odometry (docs/method.md, step 4) behind one interface, so
// that CFEAR's registration and the ones a PCL user would try instead (ICP, GICP, NDT, in the
// library cfear::baselines) run in the very same pipeline: same filter, motion compensation,
// keyframe rule, constant-velocity guess and plausibility check. A matcher keeps its own
// keyframes (the FIFO the odometry fills and trims) and registers a scan to them from a guess.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/features/surface_feature.h"
#include "cfear/pose.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

// One scan as the matcher sees it, in its own (motion-compensated) frame. The data belongs to
// the caller and is valid only during the call: a matcher copies what it keeps.
struct MatcherScan {
  const RadarPoints& points;                    // k-strongest points
  const std::vector<SurfaceFeature>& features;  // their surface points (empty when the
                                                // matcher does not use them)
  std::int64_t timestamp_us = 0;                // names the scan: a matcher may cache by it
  // Each azimuth's strongest peaks (azimuth_peaks.h), motion-compensated like `points`, made
  // on the first call (a matcher asks only for the scans it slides or keeps them of); empty
  // when the matcher does not use them
  std::function<const RadarPoints&()> peaks;
};

struct MatchResult {
  bool converged = false;
  Se2 pose;  // T_world_scan when converged
  StopReason reason = StopReason::kNotRun;
  // Degenerate geometry (a tunnel): the estimate in the directions the scene constrains,
  // the guess along the other one. Only matchers that detect degeneracy set it.
  std::optional<Se2> constrained_pose;
  // The estimate along an unconstrained direction is the guess's: nothing in the scan fixed
  // it (a degenerate scan, or a weak one the points could not place).
  bool guessed_along = false;
  // The registration was weakly constrained in one direction (degenerate, or matched
  // normals spread less than slide_max_spread).
  bool weak = false;
  // How well the scan itself fixed the pose, 0..1 (scan_report.h, ScanReport::confidence):
  // 1 when the registration constrained every direction; matchers that do not judge it give
  // 1 when converged.
  double confidence = 1.0;
  int outer_iterations = 0, inner_iterations = 0;
  // The pairs used; the PCL matchers give the number of source points registered instead,
  // since pcl::Registration does not expose its correspondences.
  int correspondences = 0;
  // Of (t_x, t_y, yaw) at the estimate (docs/method.md, eq. M10); zero from matchers that do
  // not estimate one (the PCL baselines).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

class ScanMatcher {
 public:
  virtual ~ScanMatcher() = default;
  virtual std::string name() const = 0;
  // Whether match() and addKeyframe() read MatcherScan::features (the odometry skips the
  // surface-point step otherwise).
  virtual bool usesSurfacePoints() const = 0;
  // Whether match() and addKeyframe() read MatcherScan::peaks.
  virtual bool usesPeaks() const { return false; }
  // The keyframe FIFO is the matcher's, with its length rule: addKeyframe() appends (`pose` is
  // T_world_keyframe, fixed from then on) and drops the oldest while more than
  // keyframeCapacity() remain. The odometry sets the capacity (max_keyframes) once.
  void addKeyframe(const MatcherScan& scan, const Se2& pose) {
    storeKeyframe(scan, pose);
    while (keyframeCount() > capacity_) dropOldestKeyframe();
  }
  void setKeyframeCapacity(std::size_t capacity) { capacity_ = capacity; }
  std::size_t keyframeCapacity() const { return capacity_; }
  virtual std::size_t keyframeCount() const = 0;
  virtual MatchResult match(const MatcherScan& scan, const Se2& guess) = 0;

 protected:
  // A matcher's own keyframe store: append one, drop the oldest (only when there is one).
  virtual void storeKeyframe(const MatcherScan& scan, const Se2& pose) = 0;
  virtual void dropOldestKeyframe() = 0;

 private:
  std::size_t capacity_ = static_cast<std::size_t>(-1);  // unbounded until set
};

// CFEAR's scan-to-multi-keyframe registration (cfear_matcher.h).
std::unique_ptr<ScanMatcher> makeCfearMatcher(const RegistrationParams& params);

}  // namespace cfear
