#include "cfear/registration/levenberg_marquardt.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace cfear {

namespace {

// The damping schedule (Marquardt's, with a diagonal scaled by the Hessian's own): start
// nearly Gauss-Newton, loosen after an accepted step, tighten 4x after a rejected one, and
// give up once the damping is so strong that no step can move the estimate any more.
constexpr double kInitialDamping = 1e-4;
constexpr double kDampingDown = 3.0;  // lambda /= this after a step that lowered the cost
constexpr double kDampingUp = 4.0;    // lambda *= this after one that did not
constexpr double kMinDamping = 1e-9;
constexpr double kMaxDamping = 1e8;
// Added to the Hessian's diagonal before scaling, so that a direction without curvature (a
// degenerate scene) is still damped rather than left singular.
constexpr double kDiagonalFloor = 1e-9;
constexpr double kMinStep = 1e-10;    // a step shorter than this has converged
constexpr double kTinyCost = 1e-300;  // the relative decrease of a zero cost
}  // namespace

LmOutcome levenbergMarquardt(const std::vector<ResidualTerm>& terms, CostType cost,
                             const RobustLoss& loss, int max_iterations,
                             double relative_cost_epsilon, Eigen::Vector3d& x) {
  LmOutcome out;
  Eigen::Vector3d g;
  out.cost = evaluateCost(terms, cost, loss, x, &out.hessian, &g);
  // The candidate's normal equations are built in the same pass as its cost: most steps are
  // accepted, and an accepted candidate is where the next step starts, so its cost and
  // H, g are computed once instead of twice (the same numbers, in the same order).
  Eigen::Matrix3d candidate_hessian;
  Eigen::Vector3d candidate_g;
  double lambda = kInitialDamping;
  for (int inner = 0; inner < max_iterations; ++inner) {
    ++out.iterations;
    Eigen::Matrix3d A = out.hessian;
    A.diagonal() += lambda * (out.hessian.diagonal().array() + kDiagonalFloor).matrix();
    const Eigen::Vector3d step = A.ldlt().solve(-g);
    if (!step.allFinite()) break;
    const Eigen::Vector3d candidate = x + step;
    const double candidate_cost =
        evaluateCost(terms, cost, loss, candidate, &candidate_hessian, &candidate_g);
    if (candidate_cost < out.cost) {
      const double decrease = (out.cost - candidate_cost) / std::max(out.cost, kTinyCost);
      x = candidate;
      out.cost = candidate_cost;
      out.hessian = candidate_hessian;
      g = candidate_g;
      lambda = std::max(lambda / kDampingDown, kMinDamping);
      if (decrease < relative_cost_epsilon || step.norm() < kMinStep) break;
    } else {
      lambda *= kDampingUp;
      if (lambda > kMaxDamping) break;
    }
  }
  return out;
}

}  // namespace cfear
