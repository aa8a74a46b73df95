#pragma once
// The KITTI odometry drift metric (docs/method.md, "Evaluation", eq. M15): for every start frame
// (every `step`-th) and every length L in 100, 200, ..., 800 m of ground-truth path, the
// first frame whose path distance exceeds start + L ends the segment; the segment error is
// E = (Est_s^-1 Est_e)^-1 (GT_s^-1 GT_e), translation error |t(E)| / L, rotation error
// angle(E) / L, averaged over all segments (radar_kitti_benchmark pools them). Both
// trajectories are first expressed relative to their first pose, and poses are inverted with
// a general 4x4 inverse, as the reference implementation does (it matters for files whose
// rotations were rounded and are no longer orthonormal).
#include <limits>
#include <vector>

#include "cfear/pose.h"

namespace cfear {

struct DriftSegment {
  int first_frame;
  double length_m;
  double translation_error;  // fraction (multiply by 100 for %)
  double rotation_error;     // rad per metre
};

// The figures are NaN when there is no segment (the ground-truth path is shorter than the
// first length): the drift is undefined there, and a 0 would read as a perfect run.
struct DriftResult {
  double translation_percent = std::numeric_limits<double>::quiet_NaN();    // mean over segments, %
  double rotation_deg_per_100m = std::numeric_limits<double>::quiet_NaN();  // deg / 100 m
  std::vector<DriftSegment> segments;  // empty when the path is shorter than the first length
};

// Throws cfear::Error if the two trajectories differ in length, a pose is not one
// checkEvaluatedPoses takes, step < 1, or a length is not within (0, 1e6] m. `planar`:
// pyboreas' 2-D mode, the segment error projected to the plane (x, y, yaw) before measuring it.
DriftResult kittiDrift(const Trajectory& ground_truth, const Trajectory& estimate, int step = 10,
                       const std::vector<double>& lengths_m = {100, 200, 300, 400, 500, 600, 700,
                                                               800},
                       bool planar = false);

// The overall drift of several sequences: radar_kitti_benchmark pools the segments of all
// sequences; pyboreas averages the sequences' own figures (of those with segments). NaN when
// no sequence has a segment.
enum class DriftPooling { kSegments, kSequences };
struct DriftSummary {
  double translation_percent = std::numeric_limits<double>::quiet_NaN();
  double rotation_deg_per_100m = std::numeric_limits<double>::quiet_NaN();
  std::size_t segments = 0;
};
DriftSummary overallDrift(const std::vector<DriftResult>& sequences, DriftPooling pooling);

}  // namespace cfear
