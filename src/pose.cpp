#include "cfear/pose.h"

#include <cmath>

namespace cfear {

Eigen::Matrix4d planarPose(double x_m, double y_m, double yaw_rad) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  T(0, 0) = c;
  T(0, 1) = -s;
  T(1, 0) = s;
  T(1, 1) = c;
  T(0, 3) = x_m;
  T(1, 3) = y_m;
  return T;
}

Eigen::Matrix4d poseFromXyzRpy(double x, double y, double z, double roll, double pitch,
                               double yaw) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  T(0, 3) = x;
  T(1, 3) = y;
  T(2, 3) = z;
  return T;
}

Planar toPlanar(const Eigen::Matrix4d& pose) {
  return {pose(0, 3), pose(1, 3), std::atan2(pose(1, 0), pose(0, 0))};
}

Eigen::Matrix4d rigidInverse(const Eigen::Matrix4d& pose) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  inv.topLeftCorner<3, 3>() = pose.topLeftCorner<3, 3>().transpose();
  inv.topRightCorner<3, 1>() = -inv.topLeftCorner<3, 3>() * pose.topRightCorner<3, 1>();
  return inv;
}

double pathLength_m(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    length +=
        (trajectory[i].pose.topRightCorner<3, 1>() - trajectory[i - 1].pose.topRightCorner<3, 1>())
            .norm();
  return length;
}

Trajectory relativeToFirst(const Trajectory& trajectory) {
  Trajectory out = trajectory;
  if (out.empty()) return out;
  const Eigen::Matrix4d first_inv = rigidInverse(trajectory.front().pose);
  for (auto& p : out) p.pose = first_inv * p.pose;
  return out;
}

}  // namespace cfear
