#include "cfear/registration/linear_system.h"

#include "cfear/pose.h"

namespace cfear {

double evaluateCost(const std::vector<ResidualTerm>& terms, CostType cost, const RobustLoss& loss,
                    const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  const Eigen::Matrix2d R = Se2{0, 0, x(2)}.rotation();
  const Eigen::Matrix2d dR =
      (Eigen::Matrix2d() << -R(1, 0), -R(0, 0), R(0, 0), -R(1, 0)).finished();  // dR/dyaw
  double total = 0;
  if (H) H->setZero();
  if (g) g->setZero();
  for (const ResidualTerm& t : terms) {
    const Eigen::Vector2d d = R * t.source_mean + x.head<2>() - t.target_mean;
    Eigen::Matrix<double, 2, 3> J;
    J.leftCols<2>().setIdentity();
    J.col(2) = dR * t.source_mean;
    if (cost == CostType::kP2L) {
      const double r = t.target_normal.dot(d);
      const double s = r * r;
      total += 0.5 * t.weight * loss.rho(s);
      if (H) {
        const Eigen::RowVector3d j = t.target_normal.transpose() * J;
        const double w = t.weight * loss.weight(s);
        *H += w * j.transpose() * j;
        *g += w * j.transpose() * r;
      }
    } else {
      const Eigen::Vector2d Od = t.information * d;
      const double s = d.dot(Od);
      total += 0.5 * t.weight * loss.rho(s);
      if (H) {
        const double w = t.weight * loss.weight(s);
        *H += w * J.transpose() * t.information * J;
        *g += w * J.transpose() * Od;
      }
    }
  }
  return total;
}

}  // namespace cfear
