#include "cfear/registration/levenberg_marquardt.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace cfear {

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
  double lambda = 1e-4;
  for (int inner = 0; inner < max_iterations; ++inner) {
    ++out.iterations;
    Eigen::Matrix3d A = out.hessian;
    A.diagonal() += lambda * (out.hessian.diagonal().array() + 1e-9).matrix();
    const Eigen::Vector3d step = A.ldlt().solve(-g);
    if (!step.allFinite()) break;
    const Eigen::Vector3d candidate = x + step;
    const double candidate_cost =
        evaluateCost(terms, cost, loss, candidate, &candidate_hessian, &candidate_g);
    if (candidate_cost < out.cost) {
      const double decrease = (out.cost - candidate_cost) / std::max(out.cost, 1e-300);
      x = candidate;
      out.cost = candidate_cost;
      out.hessian = candidate_hessian;
      g = candidate_g;
      lambda = std::max(lambda / 3.0, 1e-9);
      if (decrease < relative_cost_epsilon || step.norm() < 1e-10) break;
    } else {
      lambda *= 4.0;
      if (lambda > 1e8) break;
    }
  }
  return out;
}

}  // namespace cfear
