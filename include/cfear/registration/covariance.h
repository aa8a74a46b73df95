#pragma once
// The covariance of the registered pose (docs/method.md, eq. M12): the inverse Gauss-Newton
// Hessian scaled by the residual variance per degree of freedom, 2 f / (n - 3) for n
// correspondences and final cost f; infinite where H is singular.
#include <Eigen/Core>

namespace cfear {

Eigen::Matrix3d poseCovariance(const Eigen::Matrix3d& hessian, double cost, int correspondences);

}  // namespace cfear
