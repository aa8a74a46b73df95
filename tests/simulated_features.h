#pragma once
// The surface points of one simulated scan as the odometry makes them with the default
// parameters (k-strongest filter, then grid features, no motion compensation): the input of
// the registration and keyframe tests.
#include <vector>

#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/sim/simulated_sequence.h"

namespace cfear::test {

inline std::vector<SurfaceFeature> surfacePointsOf(const sim::SimulatedSequence& sim, int scan) {
  RadarPoints points;
  kStrongestPoints(sim.read(scan), {}, points);
  return gridSurfaceFeatures(points, {});
}

}  // namespace cfear::test
