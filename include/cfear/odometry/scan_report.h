#pragma once
// What the odometry reports for every scan (one row of scans.csv, io/scan_report_csv.h).
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/pose.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

/// What RadarOdometry::process() found for one scan: its pose, how the registration went,
/// how far to trust it, and the time each stage took.
struct ScanReport {
  /// The scan's timestamp (PolarScan::timestamp_us, mid-sweep), microseconds: the instant the
  /// pose refers to.
  std::int64_t timestamp_us = 0;
  Se2 pose;   ///< T_world_scan (m, rad); the world frame is the first scan's
  Se2 guess;  ///< the constant-velocity guess the registration started from (docs/method.md, M14)
  int points = 0;    ///< the scan's k-strongest points (step 1)
  int features = 0;  ///< its surface points (step 3); 0 with a matcher that does not use them
  // Wall time of each stage on the thread that runs the odometry, in ms.
  double filter_ms = 0;        ///< the k-strongest filter (step 1), ms
  double compensation_ms = 0;  ///< the motion compensation (step 2), ms
  double features_ms = 0;      ///< the surface points (step 3), ms
  double registration_ms = 0;  ///< the matcher's registration, a slide included (step 4), ms
  /// Adding the scan to the keyframe FIFO (features copied, hash grid and targets built), ms;
  /// 0 if it did not become one.
  double keyframe_ms = 0;
  /// The whole process() call (the stages and the bookkeeping between them), ms.
  double process_ms = 0;
  /// Reading the scan (PNG decoding, or rendering a simulated one), ms, filled by the runner
  /// that read it (lockstep.h), possibly on another thread; 0 if unknown.
  double decode_ms = 0;
  int outer_iterations = 0;  ///< the registration's outer (re-association) iterations
  int inner_iterations = 0;  ///< its Levenberg-Marquardt steps, over all outer iterations
  int correspondences = 0;   ///< the correspondences of its last outer iteration
  /// Why the registration stopped; kNotRun if none ran, kConverged for the first scan.
  StopReason reason = StopReason::kNotRun;
  /// The registration failed, or its result implied a speed or acceleration above
  /// OdometryConfig::max_speed_mps or max_acceleration_mps2, and the guess was used (a
  /// degenerate result keeps its constrained directions).
  bool fallback = false;
  bool keyframe = false;  ///< this scan became a keyframe
  /// How far the motion from the previous scan can be trusted, 0..1: the smaller of this
  /// scan's and the previous scan's own confidence (a step corrects what the previous pose
  /// got wrong). A scan's own: 0 for a fallback, 1 for a registration that constrained every
  /// direction, for a weak one (a degenerate scene) the clarity of the peak that placed it
  /// along its weak direction, or 0.2 when nothing did (docs/method.md, "Confidence").
  double confidence = 1.0;
  /// Whether confidence is below kLowConfidence: the step to this scan may be grossly wrong.
  bool lowConfidence() const { return confidence < kLowConfidence; }
  /// The confidence below which a scan is low confidence (docs/method.md, M21).
  static constexpr double kLowConfidence = 0.5;
  /// The registration's covariance of (t_x, t_y, yaw) (m^2, m rad, rad^2); zero for the first
  /// scan and from matchers without one. Not in scans.csv.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// The odometry's stages (decoding excluded), ms: the sum of filter_ms, compensation_ms,
  /// features_ms, registration_ms and keyframe_ms.
  double totalMs() const {
    return filter_ms + compensation_ms + features_ms + registration_ms + keyframe_ms;
  }
};

/// One run of consecutive low-confidence scans, in seconds from the first scan.
struct TimeSpan {
  double from_s = 0;      ///< the run's first scan, s from the first report
  double to_s = 0;        ///< its last scan, s from the first report (from_s for a single scan)
  std::size_t scans = 0;  ///< the scans in the run
};
/// The runs of consecutive low-confidence scans (ScanReport::lowConfidence()), in the order
/// of `reports`, timed from the first report; empty if there are none.
std::vector<TimeSpan> lowConfidenceSpans(const std::vector<ScanReport>& reports);
/// "356 scans, 12 of them low confidence: 12.0-14.8 s, 301.0 s" (at most max_spans spans, then
/// how many more).
std::string confidenceSummary(const std::vector<ScanReport>& reports, std::size_t max_spans = 8);

}  // namespace cfear
