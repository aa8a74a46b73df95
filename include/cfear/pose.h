#pragma once
// Poses. A spinning radar moves in the plane, so the pipeline works with one SE(2) type,
// cfear::Se2. The datasets' ground truth and the trajectory formats are 3-D, so a
// trajectory is a list of 4x4 homogeneous transforms (double); Se2 converts both ways.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cstdint>
#include <vector>

namespace cfear {

// A rigid motion of the plane: rotation by yaw_rad about z, then translation (x_m, y_m).
// As a pose it is T_world_frame (a point p of the frame is at R p + t in the world).
//
// Composition, inversion and between() round exactly as the products of the 4x4 matrices
// they stand for (matrix(), multiply, fromMatrix()), so a result never depends on which of
// the two forms a computation took; the angle of every result is in (-pi, pi] (tested).
struct Se2 {
  double x_m = 0, y_m = 0, yaw_rad = 0;

  static Se2 identity() { return {}; }
  // The planar part of a 3-D pose: translation x, y and the heading of its x axis.
  static Se2 fromMatrix(const Eigen::Matrix4d& pose);
  Eigen::Matrix4d matrix() const;
  Eigen::Matrix2d rotation() const;
  Eigen::Vector2d translation() const { return {x_m, y_m}; }

  // T_this * T_other: `other`, given in this frame, expressed in the frame this is given in.
  Se2 operator*(const Se2& other) const;
  // R p + t.
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;
  Se2 inverse() const;
  // Every parameter times f: at constant velocity, the motion over f times the interval of
  // this one (CFEAR's constant-velocity model scales x, y and yaw alike).
  Se2 scaled(double f) const { return {x_m * f, y_m * f, yaw_rad * f}; }
  bool allFinite() const;
};

// a^-1 b: the motion from pose a to pose b, expressed in a's frame.
Se2 between(const Se2& a, const Se2& b);

struct StampedPose {
  std::int64_t timestamp_us = 0;  // the scan timestamp convention of polar_scan.h
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};
using Trajectory = std::vector<StampedPose>;

// Active intrinsic z-y-x rotation: R = Rz(yaw) * Ry(pitch) * Rx(roll), as Oxford's SDK builds
// its transforms from (x, y, z, roll, pitch, yaw).
Eigen::Matrix4d poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
// Inverse of a rigid 3-D transform (transpose of the rotation).
Eigen::Matrix4d rigidInverse(const Eigen::Matrix4d& pose);
// Sum of the distances between consecutive positions.
double pathLength_m(const Trajectory& trajectory);
// Expresses every pose relative to the first one (first becomes identity).
Trajectory relativeToFirst(const Trajectory& trajectory);
// Projects each pose to SE(2) (x, y, yaw) and re-embeds it, dropping z, roll and pitch.
Trajectory planarized(const Trajectory& trajectory);

}  // namespace cfear
