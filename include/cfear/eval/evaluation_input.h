#pragma once
// What the evaluation takes (kittiDrift, trajectoryErrors): finite rigid poses within 1e8 m
// of the origin (kMaxPoseTranslation_m: what the trajectory readers and writers take). A NaN, an
// all-zero or scaled matrix or a pose at 1e306 m would otherwise give NaN, inf or a plausible wrong
// drift.
#include <string>

#include "cfear/io/trajectory_io.h"
#include "cfear/pose.h"

namespace cfear {

// Throws cfear::Error naming `what` ("ground truth", "estimate") and the pose's index.
void checkEvaluatedPoses(const Trajectory& trajectory, const std::string& what);

}  // namespace cfear
