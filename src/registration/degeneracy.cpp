#include "cfear/registration/degeneracy.h"

#include <Eigen/Eigenvalues>

namespace cfear {

NormalSpread normalSpread(const Eigen::Matrix2d& normal_scatter) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> scatter(normal_scatter);
  const Eigen::Vector2d eigenvalues = scatter.eigenvalues();
  return {eigenvalues(1) > 0 ? eigenvalues(0) / eigenvalues(1) : 0.0,
          scatter.eigenvectors().col(0)};
}

Se2 constrainedPose(const Se2& estimate, const Se2& guess, const Eigen::Vector2d& weak_direction) {
  const Eigen::Vector2d t_est = estimate.translation(), t_guess = guess.translation();
  const Eigen::Vector2d t = t_est + weak_direction * weak_direction.dot(t_guess - t_est);
  return {t.x(), t.y(), estimate.yaw_rad};
}

}  // namespace cfear
