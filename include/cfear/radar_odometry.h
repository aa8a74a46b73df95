#pragma once
// CFEAR radar odometry, scan by scan (cfear_method.md, steps 1-6), without any I/O:
// k-strongest filter, motion compensation with the previous motion, grid surface points,
// registration to the keyframe FIFO from a constant-velocity guess, a plausibility check
// that really falls back to the guess, and the keyframe rule. One pose per scan, at the scan
// timestamp (mid-sweep). PCL stays behind the implementation. The registration step is a
// ScanMatcher (cfear/pcl/scan_matcher.h): CFEAR's by default, or any other, such as the PCL
// baselines that cfear_compare runs through this very pipeline.
#include <memory>

#include "cfear/odometry_config.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"
#include "cfear/scan_registration.h"
#include "cfear/surface_feature.h"

namespace cfear {

class ScanMatcher;

struct ScanReport {
  std::int64_t timestamp_us = 0;
  Planar pose;  // T_world_scan
  int points = 0, features = 0;
  double filter_ms = 0, compensation_ms = 0, features_ms = 0, registration_ms = 0;
  int outer_iterations = 0, inner_iterations = 0, correspondences = 0;
  StopReason reason = StopReason::kNotRun;
  bool fallback = false;  // the registration was rejected and the guess used
  bool keyframe = false;  // this scan became a keyframe
  double totalMs() const { return filter_ms + compensation_ms + features_ms + registration_ms; }
};

class RadarOdometry {
 public:
  explicit RadarOdometry(const OdometryConfig& config);
  // The same pipeline with another registration; config.registration is then unused.
  RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher);
  ~RadarOdometry();
  RadarOdometry(const RadarOdometry&) = delete;
  RadarOdometry& operator=(const RadarOdometry&) = delete;

  // Processes the next scan (timestamps must increase; throws cfear::Error otherwise).
  ScanReport process(const PolarScan& scan);
  const Trajectory& trajectory() const { return trajectory_; }
  // Every keyframe's surface points so far, in the world frame (the keyframe map).
  const std::vector<SurfaceFeature>& keyframeMap() const { return keyframe_map_; }
  // The surface points of the last processed scan, in its own (motion-compensated) frame.
  // Both stay empty with a matcher that does not use surface points.
  const std::vector<SurfaceFeature>& lastScanFeatures() const { return last_features_; }
  const OdometryConfig& config() const { return config_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OdometryConfig config_;
  Trajectory trajectory_;
  std::vector<SurfaceFeature> keyframe_map_, last_features_;
  void addToMap(const Planar& pose);
};

}  // namespace cfear
