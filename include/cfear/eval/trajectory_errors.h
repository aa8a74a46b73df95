#pragma once
// Absolute and relative trajectory errors as the authors' evaluation prints them: ATE is the
// RMS position difference with both trajectories relative to their first pose (no further
// alignment); RPE compares consecutive-frame motions, E = dGT^-1 dEst, by |t(E)| and the
// rotation angle of E. Poses are inverted with the general 4x4 inverse, as in drift_metric.h.
#include "cfear/pose.h"

namespace cfear {

struct TrajectoryErrors {
  double ate_rmse_m = 0;
  double rpe_mean_m = 0, rpe_std_m = 0;
  double rpe_mean_deg = 0, rpe_std_deg = 0;
};
// Throws cfear::Error if the two trajectories differ in length, are empty, or hold a pose
// checkEvaluatedPoses refuses (evaluation_input.h).
TrajectoryErrors trajectoryErrors(const Trajectory& ground_truth, const Trajectory& estimate);

}  // namespace cfear
