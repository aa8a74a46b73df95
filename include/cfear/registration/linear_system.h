#pragma once
// The cost of the 2024 paper's eq. (1) over a set of correspondences and its Gauss-Newton
// normal equations in x = (t_x, t_y, yaw) (docs/method.md, step 4, eqs. M6, M9):
//   f(x) = 1/2 sum w L(s(x)),  with s = r^T r (P2P), (n_t . d)^2 (P2L) or d^T Omega d (P2D),
//   d = R(yaw) mu_s + t - mu_t,  J = dd/dx = [I | dR/dyaw mu_s],
//   H = sum w L'(s) J^T Omega J,  g = sum w L'(s) J^T Omega d  (Omega = n n^T for P2L).
#include <Eigen/Core>
#include <vector>

#include "cfear/registration/association.h"
#include "cfear/registration/robust_loss.h"

namespace cfear {

// The cost at x; with H and g, also the normal equations (overwritten).
double evaluateCost(const std::vector<ResidualTerm>& terms, CostType cost, const RobustLoss& loss,
                    const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g);

}  // namespace cfear
