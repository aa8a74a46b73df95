#pragma once
// The settings of the scan-to-multi-keyframe registration (docs/method.md, step 4), and the
// names the configuration files and reports use for its choices.
#include <string>

namespace cfear {

/// The residual of a correspondence (docs/method.md, M6), with d = R(yaw) mu_s + t - mu_t.
enum class CostType {
  kP2P,  ///< point to point, s = d^T d (cfear-3); "p2p"
  kP2L,  ///< point to line, s = (n_t . d)^2 (cfear-1, cfear-2); "p2l"
  /// Point to distribution, s = d^T (lambda I + C_t)^-1 d with C_t the target's covariance in
  /// the world frame (cfear-3-p2d and the coarse-to-fine presets); "p2d".
  kP2D
};
/// The robust loss on the squared residual s (docs/method.md, M7), with the scale
/// RegistrationParams::loss_scale.
enum class LossType {
  kNone,   ///< plain least squares, L(s) = s; "none"
  kHuber,  ///< quadratic in the residual up to the scale a, linear beyond; "huber"
  kCauchy  ///< c^2 log(1 + s / c^2): far outliers weigh less than with Huber; "cauchy"
};
/// Why a registration stopped (RegistrationResult::reason, ScanReport::reason, the reason
/// column of scans.csv through stopReasonName()).
enum class StopReason {
  /// No registration ran (the default; the odometry's first scan reports kConverged).
  kNotRun,
  kConverged,       ///< the outer loop met a stopping rule of docs/method.md, M11
  kIterationLimit,  ///< max_outer_iterations ran without one; the result is still used
  /// An outer iteration had fewer than RegistrationParams::min_correspondences: failed, the
  /// pose is the guess.
  kTooFewCorrespondences,
  /// The matched normals did not span the plane (RegistrationParams::min_normal_spread, M13):
  /// the pose is the guess; the constrained estimate keeps yaw and the cross-track position.
  kDegenerate,
  /// Nothing to register: a non-finite guess or no keyframes (and in the PCL class an empty
  /// or null cloud, or one without a finite point).
  kInvalidInput
};

/// "p2p", "p2l" or "p2d", as configuration files and reports spell the cost.
std::string costTypeName(CostType c);
/// "none", "huber" or "cauchy", as configuration files and reports spell the loss.
std::string lossTypeName(LossType l);
/// "not run", "converged", "iteration limit", "too few correspondences", "degenerate
/// geometry" or "invalid input": the reason column of scans.csv.
std::string stopReasonName(StopReason r);
/// The inverse of stopReasonName(); throws cfear::Error for any other text.
StopReason stopReasonFromName(const std::string& name);
/// The inverse of costTypeName() ("p2p", "p2l", "p2d"); throws cfear::Error for any other text.
CostType costTypeFromName(const std::string& name);
/// The inverse of lossTypeName() ("none", "huber", "cauchy"); throws cfear::Error for any
/// other text.
LossType lossTypeFromName(const std::string& name);

/// Every setting of registerToKeyframes (docs/method.md, step 4). The defaults are
/// cfear-3-p2d's on Oxford; presetConfig() sets each preset's. Configuration files take each
/// member under its own name; they and RadarOdometry refuse a value outside the range given
/// here with cfear::Error (validateConfig, odometry/config_text.h). PCL users set these
/// through PointToDistributionRegistration::setRegistrationParams or its pcl::Registration
/// setters.
struct RegistrationParams {
  CostType cost = CostType::kP2D;    ///< the residual (M6)
  LossType loss = LossType::kHuber;  ///< the loss when coarse_to_fine is off
  /// Huber's a or Cauchy's c (M7), on the residual: metres for P2P and P2L, whitened (unitless)
  /// for P2D; (0, 100].
  double loss_scale = 0.1;
  /// Coarse-to-fine (2024): Huber in the first two outer iterations, then Cauchy, with the
  /// association radius shrinking first_radius -> radius -> fine_radius (schedule.h).
  bool coarse_to_fine = false;
  bool similarity_weights = true;  ///< option 4 (correspondence_weight.h), else uniform weights
  /// Lambda of P2D, m^2, added to each target covariance before it is inverted (0.1
  /// Oxford/MulRan, 1.0 Boreas); [0, 1e6], unused by P2P and P2L.
  double regularization = 0.1;
  double normal_gate_deg = 30.0;  ///< correspondences need n_s . n_t > cos(this); (0, 180] deg
  double first_radius_m = 4.0;    ///< association radius of the first outer iteration, m
  /// Association radius afterwards, m (pcl::Registration::setMaxCorrespondenceDistance, which
  /// scales first_radius_m and fine_radius_m with it).
  double radius_m = 2.0;
  double fine_radius_m = 1.5;  ///< coarse-to-fine: the radius once the Cauchy loss is on, m
  /// Outer iterations (association, then a Levenberg-Marquardt solve) at most; [1, 1000]
  /// (pcl::Registration::setMaximumIterations).
  int max_outer_iterations = 8;
  /// Outer iterations before the stopping rules apply; coarse-to-fine forces at least 3.
  /// [0, max_outer_iterations].
  int min_outer_iterations = 2;
  /// Levenberg-Marquardt steps per outer iteration at most (M9); [1, 1000].
  int max_inner_iterations = 20;
  /// Ends both loops (M9, M11): a step that lowers the cost by less than this fraction stops
  /// Levenberg-Marquardt, a change of the mean cost per correspondence by less than this
  /// fraction stops the outer loop; (0, 1] (pcl::Registration::setEuclideanFitnessEpsilon).
  double relative_cost_epsilon = 1e-5;
  /// Outer loop: stop when one iteration moves the estimate less than this (m) and turns it
  /// less than rotation_epsilon_rad (M11); (0, 10]. pcl::Registration's transformation
  /// epsilon is its square.
  double translation_epsilon_m = 1e-4;
  double rotation_epsilon_rad = 1e-5;  ///< the turn of that rule, rad; (0, 1]
  /// Fewer correspondences in any outer iteration end the registration as
  /// StopReason::kTooFewCorrespondences, at the guess; [3, 1e6].
  int min_correspondences = 10;
  /// Degenerate geometry: the matched normals must span the plane. Their scatter matrix's
  /// eigenvalue ratio (lambda_min / lambda_max, 0..1) below this means one direction is
  /// unconstrained (a corridor): StopReason::kDegenerate (M13); [0, 1]. Real Oxford scans
  /// measure 0.43-0.71, a simulated tunnel 0.02.
  double min_normal_spread = 0.05;
  /// Slide weakly constrained scans along their weak direction on the scan's points
  /// (slide_along.h, docs/method.md M16-M19): degenerate scans before they fall back to the
  /// guess, and registered scans whose matched normals' spread is below slide_max_spread
  /// (their estimate along it may have snapped to the grid) in place of that estimate. The
  /// defaults of the slide_* settings are the middle of the range that worked on the
  /// simulated highway and motorway (docs/motorway.md, "What is not solved").
  bool slide_along_points = true;
  /// SlideParams::min_prominence: the best shift must score this fraction more than any shift
  /// 0.6 m or more from it (M19); [0, 1].
  double slide_min_prominence = 0.1;
  /// SlideParams::min_gain_share: and more than the worst shift by this share of the most the
  /// points could score (3 per point and keyframe, M19); [0, 1].
  double slide_min_gain = 0.03;
  /// SlideParams::window_m: the shifts searched along the weak direction, [-this, this] m
  /// around the start (M18); (0, 100].
  double slide_window_m = 1.5;
  /// A converged registration whose matched normals' spread (as for min_normal_spread) is
  /// below this is weak and is slid; [0, 1]. Real Oxford scans measure 0.43-0.71, 2 km of
  /// simulated urban driving at least 0.235, so no scan there is weak.
  double slide_max_spread = 0.2;
  int slide_keyframes = 3;  ///< the newest keyframes the points are scored against; [1, 100]
};

}  // namespace cfear
