#pragma once
// The accuracy of an estimate against ground truth as one figure pair: the KITTI drift
// (drift_metric.h) when the path allows a 100 m segment, otherwise the mean relative pose
// error per consecutive scan pair (trajectory_errors.h); and the count of consecutive pairs
// whose motion is off by more than 1 m or 2 degrees, failures a pipeline did not notice.
#include <cstddef>
#include <limits>

#include "cfear/pose.h"

namespace cfear {

constexpr double kGrossPairError_m = 1.0, kGrossPairError_deg = 2.0;

struct Accuracy {
  bool drift = false;                                             // which figure this is
  double translation = std::numeric_limits<double>::quiet_NaN();  // % or m per pair
  double rotation = std::numeric_limits<double>::quiet_NaN();     // deg/100 m or deg per pair
  std::size_t gross_pairs = 0;
};

// Compares the first estimate.size() poses of the ground truth; NaN figures if the estimate
// has fewer than two poses or more poses than the ground truth.
Accuracy accuracyOf(const Trajectory& estimate, const Trajectory& ground_truth);

}  // namespace cfear
