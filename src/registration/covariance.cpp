#include "cfear/registration/covariance.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace cfear {

Eigen::Matrix3d poseCovariance(const Eigen::Matrix3d& hessian, double cost, int correspondences) {
  const double dof = std::max(1, correspondences - 3);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(hessian);
  return lu.isInvertible() ? Eigen::Matrix3d(lu.inverse() * (2.0 * cost / dof))
                           : Eigen::Matrix3d::Constant(INFINITY);
}

}  // namespace cfear
