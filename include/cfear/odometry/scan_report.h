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
  double filter_ms = 0, compensation_ms = 0, features_ms = 0, registration_ms = 0;
  int outer_iterations = 0, inner_iterations = 0, correspondences = 0;
  StopReason reason = StopReason::kNotRun;
  bool fallback = false;  // the registration was rejected and the guess used
  bool keyframe = false;  // this scan became a keyframe
  double totalMs() const { return filter_ms + compensation_ms + features_ms + registration_ms; }
};

}  // namespace cfear
