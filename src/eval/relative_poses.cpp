#include "eval/relative_poses.h"

#include <algorithm>
#include <cmath>

namespace cfear::detail {

std::vector<Eigen::Matrix4d> relativeToFirstGeneral(const Trajectory& t) {
  std::vector<Eigen::Matrix4d> out;
  if (t.empty()) return out;
  const Eigen::Matrix4d first_inv = t.front().pose.inverse();
  for (const auto& p : t) out.push_back(first_inv * p.pose);
  return out;
}

double rotationAngle(const Eigen::Matrix4d& E) {
  const double d = 0.5 * (E(0, 0) + E(1, 1) + E(2, 2) - 1.0);
  return std::acos(std::clamp(d, -1.0, 1.0));
}

}  // namespace cfear::detail
