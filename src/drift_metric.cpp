#include "cfear/drift_metric.h"

#include <algorithm>
#include <cmath>

#include "cfear/error.h"

namespace cfear {

namespace {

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

}  // namespace

DriftResult kittiDrift(const Trajectory& ground_truth, const Trajectory& estimate, int step,
                       const std::vector<double>& lengths_m) {
  if (ground_truth.size() != estimate.size())
    throw Error("", "trajectories differ in length: ground truth " + std::to_string(ground_truth.size()) +
                        " poses, estimate " + std::to_string(estimate.size()));
  const auto gt = relativeToFirstGeneral(ground_truth);
  const auto est = relativeToFirstGeneral(estimate);
  std::vector<double> dist(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i)
    dist[i] = dist[i - 1] + (gt[i].topRightCorner<3, 1>() - gt[i - 1].topRightCorner<3, 1>()).norm();
  DriftResult result;
  double t_sum = 0, r_sum = 0;
  for (std::size_t first = 0; first < gt.size(); first += std::max(1, step)) {
    for (const double length : lengths_m) {
      const auto it = std::upper_bound(dist.begin() + first, dist.end(), dist[first] + length);
      if (it == dist.end()) continue;
      const std::size_t last = it - dist.begin();
      const Eigen::Matrix4d delta_gt = gt[first].inverse() * gt[last];
      const Eigen::Matrix4d delta_est = est[first].inverse() * est[last];
      const Eigen::Matrix4d E = delta_est.inverse() * delta_gt;
      const DriftSegment seg{static_cast<int>(first), length, E.topRightCorner<3, 1>().norm() / length,
                             rotationAngle(E) / length};
      t_sum += seg.translation_error;
      r_sum += seg.rotation_error;
      result.segments.push_back(seg);
    }
  }
  if (!result.segments.empty()) {
    result.translation_percent = 100.0 * t_sum / result.segments.size();
    result.rotation_deg_per_100m = 100.0 * (180.0 / M_PI) * r_sum / result.segments.size();
  }
  return result;
}

}  // namespace cfear
