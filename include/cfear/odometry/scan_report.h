#pragma once
// What the odometry reports for every scan (one row of scans.csv, io/scan_report_csv.h).
#include <cstdint>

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
  // The registration's covariance of (t_x, t_y, yaw) (m^2, m rad, rad^2); zero for the first
  // scan and from matchers without one. Not in scans.csv.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // The odometry's stages (decoding excluded).
  double totalMs() const {
    return filter_ms + compensation_ms + features_ms + registration_ms + keyframe_ms;
  }
};

}  // namespace cfear
