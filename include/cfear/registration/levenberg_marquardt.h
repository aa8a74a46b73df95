#pragma once
// The inner loop of the registration (docs/method.md, eq. M9): Levenberg-Marquardt on
// x = (t_x, t_y, yaw) with the correspondences fixed, at most max_iterations steps. The damping
// grows 4x on a rejected step and shrinks 3x on an accepted one; the loop ends when the relative
// cost decrease falls below the epsilon, the step vanishes or the damping runs away.
#include <Eigen/Core>
#include <vector>

#include "cfear/registration/linear_system.h"

namespace cfear {

struct LmOutcome {
  double cost = 0;                                    // at the final x
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();  // Gauss-Newton H at the final x
  int iterations = 0;                                 // steps tried
};

// Moves x to the minimum it reaches.
LmOutcome levenbergMarquardt(const std::vector<ResidualTerm>& terms, CostType cost,
                             const RobustLoss& loss, int max_iterations,
                             double relative_cost_epsilon, Eigen::Vector3d& x);

}  // namespace cfear
