#pragma once
// Arc-length access to a drive's path, and a quick "is this point on the road?" test, for
// placing the world around the path.
#include <Eigen/Core>
#include <unordered_map>
#include <vector>

#include "cfear/sim/motion_profile.h"

namespace cfear::sim {

class PathIndex {
 public:
  explicit PathIndex(const MotionProfile& profile);
  double length_m() const { return s_.empty() ? 0.0 : s_.back(); }
  // Position and heading at arc length s (clamped).
  Se2 at(double s_m) const;
  // Distance from p to the nearest path sample (within `radius_m`; larger values are capped).
  double distanceToPath(const Eigen::Vector2d& p, double radius_m) const;

 private:
  std::vector<double> s_;
  std::vector<Se2> poses_;
  std::unordered_map<long long, std::vector<Eigen::Vector2d>> grid_;  // 1 m samples, 5 m cells
};

}  // namespace cfear::sim
