#pragma once
// Scan-to-multi-keyframe registration (cfear_method.md, step 4; eq. 1 of the seed paper),
// free of PCL: only the current pose x = (t_x, t_y, yaw) is free, keyframe poses are fixed.
//
//   f(x) = 1/2 sum_k sum_(i,j) w_ij L(s_ij(x)),  s = squared (whitened) residual
//
// Costs: P2P  r = (R mu_s + t) - mu_t                         (2-D)
//        P2L  r = n_t . ((R mu_s + t) - mu_t)                  (1-D)
//        P2D  s = d^T (lambda I + R_k C_t R_k^T)^-1 d, d = (R mu_s + t) - mu_t
//             (the correct Mahalanobis form; the authors' release whitens with the lower
//             Cholesky factor of the inverse applied as L d, exact only for diagonal C)
// Losses on s: Huber(a) s <= a^2 ? s : 2 a sqrt(s) - a^2;  Cauchy(c) c^2 log(1 + s / c^2).
// Weights ("option 4"): S(N_s, N_t) + max(n_s . n_t, 0) + S(p_s, p_t), S(a, b) = 2 min / sum.
// Solver: outer loop re-associates, inner Levenberg-Marquardt with analytic Jacobians.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "cfear/pose.h"
#include "cfear/surface_feature.h"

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
CostType costTypeFromName(const std::string& name);  // "p2p", "p2l", "p2d"; throws cfear::Error
LossType lossTypeFromName(const std::string& name);  // "none", "huber", "cauchy"

struct RegistrationParams {
  CostType cost = CostType::kP2D;
  LossType loss = LossType::kHuber;  // the loss when coarse_to_fine is off
  double loss_scale = 0.1;           // a (Huber) or c (Cauchy)
  // Coarse-to-fine (2024): Huber in the first two outer iterations, then Cauchy, with the
  // association radius shrinking first_radius -> radius -> fine_radius (see README).
  bool coarse_to_fine = false;
  bool similarity_weights = true;  // option 4, else uniform weights
  double regularization = 0.1;     // lambda of P2D (0.1 Oxford/MulRan, 1.0 Boreas)
  double normal_gate_deg = 30.0;   // correspondences need n_s . n_t > cos(this)
  double first_radius_m = 4.0;     // association radius of the first outer iteration
  double radius_m = 2.0;           // afterwards
  double fine_radius_m = 1.5;      // coarse-to-fine: once the Cauchy loss is on
  int max_outer = 8;
  int min_outer = 2;  // coarse-to-fine forces at least 3
  int max_inner = 20;
  double relative_cost_epsilon = 1e-5;
  double translation_epsilon_m = 1e-4;  // outer loop: stop when the estimate moves less
  double rotation_epsilon_rad = 1e-5;
  int min_correspondences = 10;
  // Degenerate geometry: the matched normals must span the plane. Their scatter matrix's
  // eigenvalue ratio below this means one direction is unconstrained (a corridor).
  double min_normal_spread = 0.05;  // real Oxford scans: 0.43-0.71; a simulated tunnel: 0.02
};

// Nearest feature within a radius, in a keyframe's own frame (implemented by the PCL
// extension with the hash grid or FLANN, so the solver stays free of PCL).
class FeatureIndex {
 public:
  virtual ~FeatureIndex() = default;
  virtual bool nearestWithin(float x, float y, float radius, int& index,
                             float& sqr_distance) const = 0;
};

struct KeyframeView {
  const std::vector<SurfaceFeature>* features;  // in the keyframe's frame
  Planar pose;                                  // fixed, in the world
  const FeatureIndex* index;                    // over features' means
};

struct Correspondence {
  int source, keyframe, target;
};

struct RegistrationResult {
  Planar pose;  // estimate (the guess if it did not converge)
  bool converged = false;
  StopReason reason = StopReason::kNotRun;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (t_x, t_y, yaw)
  int outer_iterations = 0, inner_iterations = 0;
  int correspondences = 0;
  double cost = 0;           // final 1/2 sum w L(s)
  double normal_spread = 0;  // eigenvalue ratio of the matched normals' scatter
  // With degenerate geometry: the estimate in the directions the scene constrains (yaw and
  // the translation along the dominant normal), the guess along the unconstrained one.
  Planar constrained_pose;
};

// Called after each outer iteration with the estimate and the correspondences used.
using IterationCallback = std::function<void(const Planar&, const std::vector<Correspondence>&)>;

RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes,
                                       const Planar& guess, const RegistrationParams& params,
                                       const IterationCallback& callback = {});

}  // namespace cfear
