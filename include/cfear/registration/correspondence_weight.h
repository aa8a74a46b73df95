#pragma once
// The similarity weight of a correspondence, "option 4" of the authors' release, used by
// every published configuration (docs/method.md, eq. M8):
//   w = S(N_s, N_t) + max(n_s . n_t, 0) + S(p_s, p_t),  S(a, b) = 2 min(a, b) / (a + b),
// with N the points of each surface point and p its planarity. Pairs of surface points
// that look alike count up to three times as much as dissimilar ones.
#include "cfear/features/surface_feature.h"

namespace cfear {

// 2 min(a, b) / (a + b): 1 for equal values, towards 0 as they part; 0 when both are 0.
double similarity(double a, double b);

// `alignment` is n_s . n_t with both normals in the world frame.
double similarityWeight(const SurfaceFeature& source, const SurfaceFeature& target,
                        double alignment);

}  // namespace cfear
