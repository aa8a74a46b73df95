#include "cfear/registration/convergence.h"

#include <algorithm>
#include <cmath>

namespace cfear {

OuterConvergence::Verdict OuterConvergence::after(int outer, const OuterStage& stage,
                                                  double mean_cost, const Eigen::Vector3d& x_start,
                                                  const Eigen::Vector3d& x) {
  Verdict verdict = Verdict::kContinue;
  const bool same_stage = previous_stage_ && *previous_stage_ == stage;
  if (outer + 1 >= minOuterIterations(params_) && same_stage) {
    const double moved = (x.head<2>() - x_start.head<2>()).norm();
    const double turned = std::abs(x(2) - x_start(2));
    const double relative = std::abs(previous_cost_ - mean_cost) / std::max(previous_cost_, 1e-300);
    if (mean_cost > previous_cost_ * (1.0 + 1e-9))
      verdict = Verdict::kRevert;  // worse than before the re-association
    else if (relative < params_.relative_cost_epsilon ||
             (moved < params_.translation_epsilon_m && turned < params_.rotation_epsilon_rad))
      verdict = Verdict::kConverged;
  }
  previous_cost_ = mean_cost;
  previous_stage_ = stage;
  return verdict;
}

}  // namespace cfear
