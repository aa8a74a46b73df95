#include "cfear/registration/schedule.h"

#include <algorithm>

namespace cfear {

OuterStage outerStage(int outer, const RegistrationParams& params) {
  const bool fine = params.coarse_to_fine && outer >= 2;
  const LossType loss =
      params.coarse_to_fine ? (fine ? LossType::kCauchy : LossType::kHuber) : params.loss;
  const double radius =
      outer == 0 ? params.first_radius_m : (fine ? params.fine_radius_m : params.radius_m);
  return {loss, radius};
}

int minOuterIterations(const RegistrationParams& params) {
  return params.coarse_to_fine ? std::max(3, params.min_outer_iterations)
                               : params.min_outer_iterations;
}

}  // namespace cfear
