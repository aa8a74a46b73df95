#pragma once
// Poses are 4x4 homogeneous transforms (double). The radar works in the plane, but the
// datasets' ground truth and the output formats are 3-D, so one type serves both.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cstdint>
#include <vector>

namespace cfear {

struct StampedPose {
  std::int64_t timestamp_us = 0;  // the scan timestamp convention of polar_scan.h
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};
using Trajectory = std::vector<StampedPose>;

// SE(2) pose (x, y, yaw) embedded in SE(3) about the z axis.
Eigen::Matrix4d planarPose(double x_m, double y_m, double yaw_rad);
// Active intrinsic z-y-x rotation: R = Rz(yaw) * Ry(pitch) * Rx(roll), as Oxford's SDK builds
// its transforms from (x, y, z, roll, pitch, yaw).
Eigen::Matrix4d poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

struct Planar {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};
// Projects a 3-D pose onto the x-y plane: translation x, y and the heading of the x axis.
Planar toPlanar(const Eigen::Matrix4d& pose);
// Inverse of a rigid transform (transpose of the rotation).
Eigen::Matrix4d rigidInverse(const Eigen::Matrix4d& pose);
// Sum of the distances between consecutive positions.
double pathLength_m(const Trajectory& trajectory);
// Expresses every pose relative to the first one (first becomes identity).
Trajectory relativeToFirst(const Trajectory& trajectory);

}  // namespace cfear
