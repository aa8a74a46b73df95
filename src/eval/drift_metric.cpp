#include "cfear/eval/drift_metric.h"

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
                       const std::vector<double>& lengths_m, bool planar) {
  if (ground_truth.size() != estimate.size())
    throw Error("", "trajectories differ in length: ground truth " +
                        std::to_string(ground_truth.size()) + " poses, estimate " +
                        std::to_string(estimate.size()));
  const auto gt = relativeToFirstGeneral(ground_truth);
  const auto est = relativeToFirstGeneral(estimate);
  std::vector<double> dist(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i)
    dist[i] =
        dist[i - 1] + (gt[i].topRightCorner<3, 1>() - gt[i - 1].topRightCorner<3, 1>()).norm();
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
      const double t_err = planar ? std::hypot(E(0, 3), E(1, 3)) : E.topRightCorner<3, 1>().norm();
      const double r_err = planar ? std::abs(std::atan2(E(1, 0), E(0, 0))) : rotationAngle(E);
      const DriftSegment seg{static_cast<int>(first), length, t_err / length, r_err / length};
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

TrajectoryErrors trajectoryErrors(const Trajectory& ground_truth, const Trajectory& estimate) {
  if (ground_truth.size() != estimate.size())
    throw Error("", "trajectories differ in length: ground truth " +
                        std::to_string(ground_truth.size()) + " poses, estimate " +
                        std::to_string(estimate.size()));
  TrajectoryErrors e;
  if (ground_truth.empty()) return e;
  const auto gt = relativeToFirstGeneral(ground_truth);
  const auto est = relativeToFirstGeneral(estimate);
  double se = 0, t1 = 0, t2 = 0, r1 = 0, r2 = 0;
  for (std::size_t i = 0; i < gt.size(); ++i)
    se += (gt[i].topRightCorner<3, 1>() - est[i].topRightCorner<3, 1>()).squaredNorm();
  e.ate_rmse_m = std::sqrt(se / gt.size());
  const std::size_t n = gt.size() - 1;
  if (n == 0) return e;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    const Eigen::Matrix4d E =
        (gt[i - 1].inverse() * gt[i]).inverse() * (est[i - 1].inverse() * est[i]);
    const double t = E.topRightCorner<3, 1>().norm(), r = rotationAngle(E) * 180.0 / M_PI;
    t1 += t, t2 += t * t, r1 += r, r2 += r * r;
  }
  e.rpe_mean_m = t1 / n;
  e.rpe_std_m = std::sqrt(std::max(0.0, t2 / n - e.rpe_mean_m * e.rpe_mean_m));
  e.rpe_mean_deg = r1 / n;
  e.rpe_std_deg = std::sqrt(std::max(0.0, r2 / n - e.rpe_mean_deg * e.rpe_mean_deg));
  return e;
}

}  // namespace cfear
