#pragma once
// Which loss and association radius each outer iteration uses (docs/method.md, eq. M10).
//
// Without coarse-to-fine: the configured loss throughout, the radius first_radius_m (4 m) in
// the first outer iteration and radius_m (2 m) afterwards, as the authors' release does.
// Coarse-to-fine (the 2024 paper gives the idea but not the schedule; this one is ours):
// Huber at first_radius_m, Huber at radius_m, then Cauchy at fine_radius_m until convergence,
// at least three outer iterations. The convex Huber loss with a wide radius pulls in a guess
// that is metres off; inside the basin the Cauchy loss rejects outliers harder and the
// tighter radius stops surface points from pairing with the wrong neighbour.
#include "cfear/registration/registration_params.h"

namespace cfear {

struct OuterStage {
  LossType loss;
  double radius_m;
  bool operator==(const OuterStage& o) const { return loss == o.loss && radius_m == o.radius_m; }
};

// The stage of outer iteration `outer` (0-based).
OuterStage outerStage(int outer, const RegistrationParams& params);
// Outer iterations before convergence may be declared.
int minOuterIterations(const RegistrationParams& params);

}  // namespace cfear
