#pragma once
// What the odometry reports for every scan (one row of scans.csv, io/scan_report_csv.h).
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/pose.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

struct ScanReport {
  std::int64_t timestamp_us = 0;
  Se2 pose;   // T_world_scan
  Se2 guess;  // the constant-velocity guess the registration started from (docs/method.md, M14)
  int points = 0, features = 0;
  // Wall time of each stage on the thread that runs the odometry, in ms. keyframe_ms: adding
  // the scan to the keyframe FIFO (features copied, hash grid and targets built), 0 if it did
  // not become one. process_ms: the whole process() call (the stages and the bookkeeping
  // between them). decode_ms: reading the scan (PNG decoding, or rendering a simulated one),
  // filled by the runner that read it (lockstep.h), possibly on another thread; 0 if unknown.
  double filter_ms = 0, compensation_ms = 0, features_ms = 0, registration_ms = 0;
  double keyframe_ms = 0, process_ms = 0, decode_ms = 0;
  int outer_iterations = 0, inner_iterations = 0, correspondences = 0;
  StopReason reason = StopReason::kNotRun;
  bool fallback = false;  // the registration was rejected and the guess used
  bool keyframe = false;  // this scan became a keyframe
  // How far the motion from the previous scan can be trusted, 0..1: the smaller of this
  // scan's and the previous scan's own confidence (a step corrects what the previous pose
  // got wrong). A scan's own: 0 for a fallback, 1 for a registration that constrained every
  // direction, for a weak one (a degenerate scene) the clarity of the peak that placed it
  // along its weak direction, or 0.2 when nothing did (docs/method.md, "Confidence").
  double confidence = 1.0;
  bool lowConfidence() const { return confidence < kLowConfidence; }
  static constexpr double kLowConfidence = 0.5;
  // The registration's covariance of (t_x, t_y, yaw) (m^2, m rad, rad^2); zero for the first
  // scan and from matchers without one. Not in scans.csv.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // The odometry's stages (decoding excluded).
  double totalMs() const {
    return filter_ms + compensation_ms + features_ms + registration_ms + keyframe_ms;
  }
};

// The runs of low-confidence scans, in seconds from the first scan.
struct TimeSpan {
  double from_s = 0, to_s = 0;
  std::size_t scans = 0;
};
std::vector<TimeSpan> lowConfidenceSpans(const std::vector<ScanReport>& reports);
// "356 scans, 12 of them low confidence: 12.0-14.8 s, 301.0 s" (at most max_spans spans, then
// how many more).
std::string confidenceSummary(const std::vector<ScanReport>& reports, std::size_t max_spans = 8);

}  // namespace cfear
