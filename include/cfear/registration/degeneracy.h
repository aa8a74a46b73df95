#pragma once
// Degenerate geometry (docs/method.md, eq. M13). The matched target normals must span the
// plane: in a straight tunnel they all point across it and nothing constrains the motion
// along it. The eigenvalue ratio of their scatter sum n n^T measures that (real Oxford scans
// 0.43-0.71, a simulated tunnel 0.02); the eigenvector of the smaller eigenvalue is the
// unconstrained direction.
#include <Eigen/Core>

#include "cfear/pose.h"

namespace cfear {

struct NormalSpread {
  double ratio = 0;  // lambda_min / lambda_max of the scatter, 0 if it is zero
  Eigen::Vector2d weak_direction = Eigen::Vector2d::UnitX();
};
NormalSpread normalSpread(const Eigen::Matrix2d& normal_scatter);

// The estimate in every direction the scene constrains (its yaw, and its translation across
// `weak_direction`), the guess along `weak_direction`.
Se2 constrainedPose(const Se2& estimate, const Se2& guess, const Eigen::Vector2d& weak_direction);

}  // namespace cfear
