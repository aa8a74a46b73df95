#include "cfear/eval/pair_accuracy.h"

#include <cmath>

#include "cfear/angles.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/trajectory_errors.h"

namespace cfear {

std::vector<char> grossPairs(const Trajectory& est, const Trajectory& gt) {
  std::vector<char> gross;
  if (est.size() > gt.size()) return gross;
  gross.assign(est.size(), 0);
  for (std::size_t i = 1; i < est.size(); ++i) {
    const Eigen::Matrix4d e = rigidInverse(rigidInverse(gt[i - 1].pose) * gt[i].pose) *
                              (rigidInverse(est[i - 1].pose) * est[i].pose);
    const Se2 p = Se2::fromMatrix(e);
    gross[i] = std::hypot(p.x_m, p.y_m) > kGrossPairError_m ||
               degreesFromRadians(std::abs(p.yaw_rad)) > kGrossPairError_deg;
  }
  return gross;
}

FlagDetection flagDetection(const std::vector<char>& flagged, const std::vector<char>& gross,
                            std::size_t from) {
  FlagDetection d;
  for (std::size_t i = from; i < flagged.size() && i < gross.size(); ++i) {
    ++d.scans;
    d.flagged += flagged[i] != 0;
    d.gross += gross[i] != 0;
    d.gross_flagged += gross[i] && flagged[i];
  }
  return d;
}

Accuracy accuracyOf(const Trajectory& est, const Trajectory& ground_truth) {
  Accuracy a;
  if (est.size() < 2 || est.size() > ground_truth.size()) return a;
  const Trajectory gt(ground_truth.begin(),
                      ground_truth.begin() + static_cast<std::ptrdiff_t>(est.size()));
  for (const char g : grossPairs(est, gt)) a.gross_pairs += g != 0;
  const DriftResult drift = kittiDrift(gt, est);
  if (!drift.segments.empty()) {
    a.drift = true;
    a.translation = drift.translation_percent;
    a.rotation = drift.rotation_deg_per_100m;
  } else {
    const TrajectoryErrors e = trajectoryErrors(gt, est);
    a.translation = e.rpe_mean_m;
    a.rotation = e.rpe_mean_deg;
  }
  return a;
}

}  // namespace cfear
