#include "cfear/sim/path_index.h"

#include <algorithm>
#include <cmath>

namespace cfear::sim {

namespace {
constexpr double kCell = 5.0;
long long cellKey(double x, double y) {
  const auto ix = static_cast<long long>(std::floor(x / kCell)),
             iy = static_cast<long long>(std::floor(y / kCell));
  return ix * 1000003LL + iy;
}
}  // namespace

PathIndex::PathIndex(const MotionProfile& profile) {
  double s = 0;
  const auto& samples = profile.samples();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      const double ds =
          std::hypot(samples[i].x_m - samples[i - 1].x_m, samples[i].y_m - samples[i - 1].y_m);
      if (ds < 1e-6) continue;  // standing still adds no path
      s += ds;
    }
    s_.push_back(s);
    poses_.push_back({samples[i].x_m, samples[i].y_m, samples[i].yaw_rad});
  }
  for (double t = 0; t <= length_m(); t += 1.0) {
    const Se2 p = at(t);
    grid_[cellKey(p.x_m, p.y_m)].emplace_back(p.x_m, p.y_m);
  }
}

Se2 PathIndex::at(double s_m) const {
  if (s_.empty()) return {};
  // Beyond the ends the path goes on straight, so the world extends past start and finish.
  auto extend = [](const Se2& p, double ds) {
    return Se2{p.x_m + ds * std::cos(p.yaw_rad), p.y_m + ds * std::sin(p.yaw_rad), p.yaw_rad};
  };
  if (s_m <= 0) return extend(poses_.front(), s_m);
  if (s_m >= s_.back()) return extend(poses_.back(), s_m - s_.back());
  const auto hi = std::upper_bound(s_.begin(), s_.end(), s_m);
  const std::size_t j = hi - s_.begin();
  const double u = (s_m - s_[j - 1]) / (s_[j] - s_[j - 1]);
  const Se2& a = poses_[j - 1];
  const Se2& b = poses_[j];
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m),
          a.yaw_rad + u * (b.yaw_rad - a.yaw_rad)};
}

double PathIndex::distanceToPath(const Eigen::Vector2d& p, double radius_m) const {
  double best = radius_m;
  const int reach = static_cast<int>(std::ceil(radius_m / kCell));
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy) {
      const auto it = grid_.find(cellKey(p.x() + dx * kCell, p.y() + dy * kCell));
      if (it == grid_.end()) continue;
      for (const auto& q : it->second) best = std::min(best, (q - p).norm());
    }
  return best;
}

}  // namespace cfear::sim
