#pragma once
// The accuracy of an estimate against ground truth as one figure pair: the KITTI drift
// (drift_metric.h) when the path allows a 100 m segment, otherwise the mean relative pose
// error per consecutive scan pair (trajectory_errors.h); and the count of consecutive pairs
// whose motion is off by more than 1 m or 2 degrees, failures a pipeline did not notice.
#include <cstddef>
#include <limits>
#include <vector>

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

// By scan k of the estimate: whether the motion from scan k - 1 to k is off by more than 1 m
// or 2 degrees (index 0: false). Empty if the estimate has more poses than the ground truth.
std::vector<char> grossPairs(const Trajectory& estimate, const Trajectory& ground_truth);

// How well a per-scan flag (a low confidence) finds the gross pairs, from scan `from` on.
struct FlagDetection {
  std::size_t gross = 0, gross_flagged = 0;  // gross pairs, and those flagged
  std::size_t scans = 0, flagged = 0;        // scans, and those flagged
};
FlagDetection flagDetection(const std::vector<char>& flagged, const std::vector<char>& gross,
                            std::size_t from = 0);

}  // namespace cfear
