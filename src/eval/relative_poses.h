#pragma once
// Shared by the drift metric and the trajectory errors: both express trajectories relative to
// their first pose with the general 4x4 inverse, as radar_kitti_benchmark does (files that
// round their entries have rotations that are no longer orthonormal).
#include <vector>

#include "cfear/pose.h"

namespace cfear::detail {

std::vector<Eigen::Matrix4d> relativeToFirstGeneral(const Trajectory& trajectory);
// The rotation angle of a 3-D transform from its trace, clamped into acos' domain.
double rotationAngle(const Eigen::Matrix4d& transform);

}  // namespace cfear::detail
