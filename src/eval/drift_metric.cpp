#include "cfear/eval/drift_metric.h"

#include <algorithm>
#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/eval/evaluation_input.h"
#include "eval/relative_poses.h"

namespace cfear {

using detail::relativeToFirstGeneral;
using detail::rotationAngle;

DriftResult kittiDrift(const Trajectory& ground_truth, const Trajectory& estimate, int step,
                       const std::vector<double>& lengths_m, bool planar) {
  if (ground_truth.size() != estimate.size())
    throw Error("", "trajectories differ in length: ground truth " +
                        std::to_string(ground_truth.size()) + " poses, estimate " +
                        std::to_string(estimate.size()));
  if (ground_truth.empty()) throw Error("", "no poses to evaluate");
  if (step < 1) throw Error("", "the segment step must be at least 1 frame");
  if (lengths_m.empty()) throw Error("", "no segment length given");
  if (lengths_m.size() > 100) throw Error("", "over 100 segment lengths (KITTI uses 8)");
  for (const double length : lengths_m)
    if (!(length > 0 && length <= 1e6))
      throw Error("", "segment length " + std::to_string(length) + " m is not within (0, 1e6] m");
  checkEvaluatedPoses(ground_truth, "ground truth");
  checkEvaluatedPoses(estimate, "estimate");
  const auto gt = relativeToFirstGeneral(ground_truth);
  const auto est = relativeToFirstGeneral(estimate);
  std::vector<double> dist(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i)
    dist[i] =
        dist[i - 1] + (gt[i].topRightCorner<3, 1>() - gt[i - 1].topRightCorner<3, 1>()).norm();
  DriftResult result;
  double t_sum = 0, r_sum = 0;
  for (std::size_t first = 0; first < gt.size(); first += static_cast<std::size_t>(step)) {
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
    result.rotation_deg_per_100m = 100.0 * (180.0 / kPi) * r_sum / result.segments.size();
  }
  return result;
}

DriftSummary overallDrift(const std::vector<DriftResult>& sequences, DriftPooling pooling) {
  DriftSummary summary;
  double t = 0, r = 0;
  std::size_t with_segments = 0;  // a sequence shorter than the first length has no figure
  for (const DriftResult& d : sequences) {
    if (d.segments.empty()) continue;
    summary.segments += d.segments.size();
    ++with_segments;
    if (pooling == DriftPooling::kSequences) {
      t += d.translation_percent, r += d.rotation_deg_per_100m;
    } else {
      for (const DriftSegment& s : d.segments) t += s.translation_error, r += s.rotation_error;
    }
  }
  if (with_segments == 0) return summary;
  if (pooling == DriftPooling::kSequences) {
    t /= static_cast<double>(with_segments);
    r /= static_cast<double>(with_segments);
  } else {
    t *= 100.0 / summary.segments;
    r *= 100.0 * 180.0 / kPi / summary.segments;  // per 100 m, in degrees
  }
  summary.translation_percent = t;
  summary.rotation_deg_per_100m = r;
  return summary;
}

}  // namespace cfear
