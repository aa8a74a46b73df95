#pragma once
// Scan-to-multi-keyframe registration, the 2024 paper's eq. (1) (docs/method.md, step 4):
//
//   f(x) = sum_k sum_(i,j) w_ij L(g(m_j^k, m_i^t, x)),  x = T_world_scan in SE(2),
//
// with the keyframe poses fixed. An outer loop re-associates (association.h) at the stage the
// schedule gives (schedule.h), an inner Levenberg-Marquardt loop solves with the
// correspondences fixed (levenberg_marquardt.h), until the outer loop converges
// (convergence.h). The result carries its covariance (covariance.h) and, when the scene leaves
// a direction unconstrained, is reported degenerate with the constrained estimate
// (degeneracy.h). Free of PCL: cfear::PointToDistributionRegistration wraps it for PCL users.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pose.h"
#include "cfear/registration/correspondence.h"
#include "cfear/registration/keyframe_view.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

struct RegistrationResult {
  Se2 pose;  // the estimate (the guess if it did not converge)
  bool converged = false;
  StopReason reason = StopReason::kNotRun;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (t_x, t_y, yaw)
  int outer_iterations = 0, inner_iterations = 0;
  int correspondences = 0;
  double cost = 0;           // final 1/2 sum w L(s)
  double normal_spread = 0;  // eigenvalue ratio of the matched normals' scatter
  // With degenerate geometry: the estimate in the directions the scene constrains (yaw and
  // the translation along the dominant normal), the guess along the unconstrained one.
  Se2 constrained_pose;
  // The matched normals' weakest direction (world frame): the unconstrained one when degenerate.
  Eigen::Vector2d weak_direction = Eigen::Vector2d::UnitX();
};

// Called after each outer iteration with the estimate and the correspondences used.
using IterationCallback = std::function<void(const Se2&, const std::vector<Correspondence>&)>;

// The buffers one registration fills (registration_scratch.h, not installed: internals).
struct RegistrationScratch;

RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes, const Se2& guess,
                                       const RegistrationParams& params,
                                       const IterationCallback& callback = {});
RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes, const Se2& guess,
                                       const RegistrationParams& params,
                                       RegistrationScratch& scratch,
                                       const IterationCallback& callback = {});

}  // namespace cfear
