#include "cfear/registration/linear_system.h"

#include "cfear/pose.h"

namespace cfear {

namespace {

// The loop below, compiled once per loss, cost and whether H is wanted: the registration's
// inner loop runs it thousands of times per scan, and a switch on the loss type and two
// branches per term cost as much as the arithmetic.
template <LossType kLoss, bool kPointToLine, bool kWithNormalEquations>
double costOver(const std::vector<ResidualTerm>& terms, const RobustLoss& loss,
                const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  const RobustLoss fixed{kLoss, loss.scale};
  const Eigen::Matrix2d R = Se2{0, 0, x(2)}.rotation();
  const double c = R(0, 0), s = R(1, 0), tx = x(0), ty = x(1);
  double total = 0;
  double h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0, g0 = 0, g1 = 0, g2 = 0;
  for (const ResidualTerm& t : terms) {
    const double mx = t.source_mean.x(), my = t.source_mean.y();
    const double dx = c * mx - s * my + tx - t.target_mean.x();
    const double dy = s * mx + c * my + ty - t.target_mean.y();
    const double ax = -s * mx - c * my, ay = c * mx - s * my;  // dR/dyaw mu_s
    if constexpr (kPointToLine) {
      const double nx = t.target_normal.x(), ny = t.target_normal.y();
      const double r = nx * dx + ny * dy;
      const double sq = r * r;
      total += 0.5 * t.weight * fixed.rho(sq);
      if constexpr (kWithNormalEquations) {
        const double w = t.weight * fixed.weight(sq);
        const double j2 = nx * ax + ny * ay;  // the row n^T J = (nx, ny, n . a)
        h00 += w * nx * nx, h01 += w * nx * ny, h02 += w * nx * j2;
        h11 += w * ny * ny, h12 += w * ny * j2, h22 += w * j2 * j2;
        g0 += w * nx * r, g1 += w * ny * r, g2 += w * j2 * r;
      }
    } else {
      const double o00 = t.information(0, 0), o01 = t.information(0, 1), o11 = t.information(1, 1);
      const double odx = o00 * dx + o01 * dy, ody = o01 * dx + o11 * dy;  // Omega d
      const double sq = dx * odx + dy * ody;
      total += 0.5 * t.weight * fixed.rho(sq);
      if constexpr (kWithNormalEquations) {
        const double w = t.weight * fixed.weight(sq);
        const double oax = o00 * ax + o01 * ay, oay = o01 * ax + o11 * ay;  // Omega a
        h00 += w * o00, h01 += w * o01, h02 += w * oax;
        h11 += w * o11, h12 += w * oay, h22 += w * (ax * oax + ay * oay);
        g0 += w * odx, g1 += w * ody, g2 += w * (ax * odx + ay * ody);
      }
    }
  }
  if constexpr (kWithNormalEquations) {
    *H << h00, h01, h02, h01, h11, h12, h02, h12, h22;
    *g << g0, g1, g2;
  }
  return total;
}

template <LossType kLoss>
double costWithLoss(const std::vector<ResidualTerm>& terms, CostType cost, const RobustLoss& loss,
                    const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  const bool p2l = cost == CostType::kP2L;
  if (H && g)
    return p2l ? costOver<kLoss, true, true>(terms, loss, x, H, g)
               : costOver<kLoss, false, true>(terms, loss, x, H, g);
  return p2l ? costOver<kLoss, true, false>(terms, loss, x, H, g)
             : costOver<kLoss, false, false>(terms, loss, x, H, g);
}

}  // namespace

// J = [I | a] with a = dR/dyaw mu_s, so J^T Omega J and J^T Omega d need only Omega, Omega a
// and Omega d: written out over the 6 distinct entries of the symmetric H instead of two
// general 3x2 by 2x3 products.
double evaluateCost(const std::vector<ResidualTerm>& terms, CostType cost, const RobustLoss& loss,
                    const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  if (H && !g) {
    Eigen::Vector3d unused;
    return evaluateCost(terms, cost, loss, x, H, &unused);
  }
  if (g && !H) {
    Eigen::Matrix3d unused;
    return evaluateCost(terms, cost, loss, x, &unused, g);
  }
  switch (loss.type) {
    case LossType::kHuber:
      return costWithLoss<LossType::kHuber>(terms, cost, loss, x, H, g);
    case LossType::kCauchy:
      return costWithLoss<LossType::kCauchy>(terms, cost, loss, x, H, g);
    case LossType::kNone:
      break;
  }
  return costWithLoss<LossType::kNone>(terms, cost, loss, x, H, g);
}

}  // namespace cfear
