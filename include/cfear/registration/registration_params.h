#pragma once
// The settings of the scan-to-multi-keyframe registration (docs/method.md, step 4), and the
// names the configuration files and reports use for its choices.
#include <string>

namespace cfear {

enum class CostType { kP2P, kP2L, kP2D };
enum class LossType { kNone, kHuber, kCauchy };
enum class StopReason {
  kNotRun,
  kConverged,
  kIterationLimit,
  kTooFewCorrespondences,
  kDegenerate,
  kInvalidInput
};

std::string costTypeName(CostType c);
std::string lossTypeName(LossType l);
std::string stopReasonName(StopReason r);
StopReason stopReasonFromName(const std::string& name);  // throws cfear::Error
CostType costTypeFromName(const std::string& name);      // "p2p", "p2l", "p2d"; throws cfear::Error
LossType lossTypeFromName(const std::string& name);      // "none", "huber", "cauchy"

struct RegistrationParams {
  CostType cost = CostType::kP2D;
  LossType loss = LossType::kHuber;  // the loss when coarse_to_fine is off
  double loss_scale = 0.1;           // a (Huber) or c (Cauchy), on the residual (m, or whitened)
  // Coarse-to-fine (2024): Huber in the first two outer iterations, then Cauchy, with the
  // association radius shrinking first_radius -> radius -> fine_radius (schedule.h).
  bool coarse_to_fine = false;
  bool similarity_weights = true;  // option 4 (correspondence_weight.h), else uniform weights
  double regularization = 0.1;     // lambda of P2D, m^2 (0.1 Oxford/MulRan, 1.0 Boreas)
  double normal_gate_deg = 30.0;   // correspondences need n_s . n_t > cos(this)
  double first_radius_m = 4.0;     // association radius of the first outer iteration
  double radius_m = 2.0;           // afterwards
  double fine_radius_m = 1.5;      // coarse-to-fine: once the Cauchy loss is on
  int max_outer_iterations = 8;
  int min_outer_iterations = 2;  // coarse-to-fine forces at least 3
  int max_inner_iterations = 20;
  double relative_cost_epsilon = 1e-5;
  double translation_epsilon_m = 1e-4;  // outer loop: stop when the estimate moves less
  double rotation_epsilon_rad = 1e-5;
  int min_correspondences = 10;
  // Degenerate geometry: the matched normals must span the plane. Their scatter matrix's
  // eigenvalue ratio below this means one direction is unconstrained (a corridor).
  double min_normal_spread = 0.05;  // real Oxford scans: 0.43-0.71; a simulated tunnel: 0.02
  // Weakly constrained scans: the weak direction from the k-strongest points (slide_along.h),
  // for degenerate scans before the guess, for registered scans whose matched normals'
  // spread is below slide_max_spread (their estimate along it may have snapped to the grid)
  // in place of it. The defaults are the middle of the range that worked on the simulated
  // highway and motorway (README, "Beyond CFEAR").
  bool slide_along_points = true;
  double slide_min_prominence = 0.1;  // SlideParams::min_prominence
  double slide_min_gain = 0.03;       // SlideParams::min_gain_share
  double slide_window_m = 1.5;        // SlideParams::window_m
  double slide_max_spread = 0.2;
  int slide_keyframes = 3;  // the newest keyframes the points are scored against
};

}  // namespace cfear
