#include "cfear/pose.h"

#include <cmath>

namespace cfear {

// The operations below are written out term by term in the order Eigen evaluates the
// corresponding 4x4 products (each coefficient accumulates lhs(i, k) * rhs(k, j) for k = 0..3;
// the terms with a 0 or 1 entry leave the value unchanged), so that Se2 arithmetic and matrix
// arithmetic give the same bits. tests/core/test_pose.cpp checks this on random poses.

Se2 Se2::fromMatrix(const Eigen::Matrix4d& pose) {
  return {pose(0, 3), pose(1, 3), std::atan2(pose(1, 0), pose(0, 0))};
}

Eigen::Matrix4d Se2::matrix() const {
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

Eigen::Matrix2d Se2::rotation() const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

Se2 Se2::operator*(const Se2& b) const {
  const double ca = std::cos(yaw_rad), sa = std::sin(yaw_rad);
  const double cb = std::cos(b.yaw_rad), sb = std::sin(b.yaw_rad);
  const double r00 = ca * cb + -sa * sb, r10 = sa * cb + ca * sb;
  return {(ca * b.x_m + -sa * b.y_m) + x_m, (sa * b.x_m + ca * b.y_m) + y_m, std::atan2(r10, r00)};
}

Eigen::Vector2d Se2::operator*(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {(c * p.x() + -s * p.y()) + x_m, (s * p.x() + c * p.y()) + y_m};
}

Se2 Se2::inverse() const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {-c * x_m + -s * y_m, s * x_m + -c * y_m, std::atan2(-s, c)};
}

bool Se2::allFinite() const {
  return std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(yaw_rad);
}

Se2 between(const Se2& a, const Se2& b) {
  const double ca = std::cos(a.yaw_rad), sa = std::sin(a.yaw_rad);
  const double cb = std::cos(b.yaw_rad), sb = std::sin(b.yaw_rad);
  // The inverse of a as rigidInverse() forms it: R^T and -R^T t.
  const double ix = -ca * a.x_m + -sa * a.y_m, iy = sa * a.x_m + -ca * a.y_m;
  const double r00 = ca * cb + sa * sb, r10 = -sa * cb + ca * sb;
  return {(ca * b.x_m + sa * b.y_m) + ix, (-sa * b.x_m + ca * b.y_m) + iy, std::atan2(r10, r00)};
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

Trajectory planarized(const Trajectory& trajectory) {
  Trajectory out = trajectory;
  for (auto& p : out) p.pose = Se2::fromMatrix(p.pose).matrix();
  return out;
}

}  // namespace cfear
