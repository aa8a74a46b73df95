#pragma once
// When the outer (re-association) loop stops (docs/method.md, eq. M11). Two consecutive
// outer iterations are compared only when they ran at the same stage (loss and radius), and
// only once the minimum number of outer iterations has run. Across a re-association the
// number of terms changes, so the mean cost per term is compared: if it rose, the last
// iteration is undone; if it fell by less than the relative epsilon, or the estimate moved
// less than the translation and rotation epsilons, the registration has converged.
#include <Eigen/Core>
#include <optional>

#include "cfear/registration/registration_params.h"
#include "cfear/registration/schedule.h"

namespace cfear {

class OuterConvergence {
 public:
  enum class Verdict { kContinue, kConverged, kRevert };
  explicit OuterConvergence(const RegistrationParams& params) : params_(params) {}
  // After outer iteration `outer` (0-based) ran at `stage`, moving the estimate from x_start
  // to x and ending with `mean_cost` per term.
  Verdict after(int outer, const OuterStage& stage, double mean_cost,
                const Eigen::Vector3d& x_start, const Eigen::Vector3d& x);

 private:
  RegistrationParams params_;
  std::optional<OuterStage> previous_stage_;
  double previous_cost_ = -1;
};

}  // namespace cfear
