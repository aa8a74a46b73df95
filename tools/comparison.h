#pragma once
// cfear_compare's engine: several odometry pipelines that differ only in their registration
// (a ScanMatcher) run in lockstep over one scan sequence, so that every method sees the
// identical scans, decoded once; each process() call is timed on its own, single thread.
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfear/baselines/pcl_baseline_matcher.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/pose.h"

namespace cfear::cli {

// One method with one setting.
struct Contender {
  std::string method;                   // "cfear-ctf-s10", "pcl-icp", ...
  std::string setting;                  // what was chosen, in words
  OdometryConfig config;                // the pipeline (and, for ours, the registration)
  std::optional<PclMatcherParams> pcl;  // set for the PCL methods, empty for CFEAR's
  // Filled by runLockstep:
  std::unique_ptr<RadarOdometry> odometry;
  std::vector<double> ms_per_scan;  // wall time of each process() call
  std::size_t fallbacks = 0;        // scans whose registration failed or was implausible
  std::string error;                // non-empty if the pipeline threw (it then stops)
};

// Runs every contender over the first `scans` scans of `sequence` (decoding the next scan on
// a second thread meanwhile). `label` names the progress line.
void runLockstep(const ScanSequence& sequence, std::size_t scans,
                 const std::vector<Contender*>& contenders, const std::string& label, bool quiet);

// Accuracy against ground truth: the KITTI drift when the path allows a 100 m segment,
// otherwise the mean relative pose error per consecutive scan pair.
struct Accuracy {
  bool drift = false;
  double translation = std::numeric_limits<double>::quiet_NaN();  // % or m per pair
  double rotation = std::numeric_limits<double>::quiet_NaN();     // deg/100 m or deg per pair
  // Consecutive scan pairs whose motion is off by more than kGrossPairError_m or
  // kGrossPairError_deg: failures the pipeline did not notice.
  std::size_t gross_pairs = 0;
};
constexpr double kGrossPairError_m = 1.0, kGrossPairError_deg = 2.0;
Accuracy accuracyOf(const Contender& c, const Trajectory& ground_truth);

}  // namespace cfear::cli
