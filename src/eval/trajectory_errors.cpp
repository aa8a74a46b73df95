#include "cfear/eval/trajectory_errors.h"

#include <algorithm>
#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/eval/evaluation_input.h"
#include "eval/relative_poses.h"

namespace cfear {

using detail::relativeToFirstGeneral;
using detail::rotationAngle;

TrajectoryErrors trajectoryErrors(const Trajectory& ground_truth, const Trajectory& estimate) {
  if (ground_truth.size() != estimate.size())
    throw Error("", "trajectories differ in length: ground truth " +
                        std::to_string(ground_truth.size()) + " poses, estimate " +
                        std::to_string(estimate.size()));
  if (ground_truth.empty()) throw Error("", "no poses to evaluate");
  checkEvaluatedPoses(ground_truth, "ground truth");
  checkEvaluatedPoses(estimate, "estimate");
  TrajectoryErrors e;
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
    const double t = E.topRightCorner<3, 1>().norm(), r = degreesFromRadians(rotationAngle(E));
    t1 += t, t2 += t * t, r1 += r, r2 += r * r;
  }
  e.rpe_mean_m = t1 / n;
  e.rpe_std_m = std::sqrt(std::max(0.0, t2 / n - e.rpe_mean_m * e.rpe_mean_m));
  e.rpe_mean_deg = r1 / n;
  e.rpe_std_deg = std::sqrt(std::max(0.0, r2 / n - e.rpe_mean_deg * e.rpe_mean_deg));
  return e;
}

}  // namespace cfear
