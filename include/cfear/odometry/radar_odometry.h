#pragma once
// CFEAR radar odometry, scan by scan (docs/method.md, steps 1-6), without any I/O:
// k-strongest filter, motion compensation with the previous motion, grid surface points,
// registration to the keyframe FIFO from a constant-velocity guess, a plausibility check
// that really falls back to the guess, and the keyframe rule. One pose per scan, at the scan
// timestamp (mid-sweep). The registration step is a ScanMatcher (scan_matcher.h): CFEAR's by
// default, or any other, such as the PCL baselines that cfear_compare runs through this very
// pipeline.
#include <memory>

#include "cfear/features/grid_features.h"
#include "cfear/features/radar_point.h"
#include "cfear/features/surface_feature.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/odometry/scan_matcher.h"
#include "cfear/odometry/scan_report.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"

namespace cfear {

class RadarOdometry {
 public:
  explicit RadarOdometry(const OdometryConfig& config);
  // The same pipeline with another registration; config.registration is then unused.
  RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher);
  RadarOdometry(const RadarOdometry&) = delete;
  RadarOdometry& operator=(const RadarOdometry&) = delete;

  // Processes the next scan (timestamps must increase; throws cfear::Error otherwise).
  ScanReport process(const PolarScan& scan);
  const Trajectory& trajectory() const { return trajectory_; }
  // Every keyframe's surface points so far, in the world frame (the keyframe map).
  const std::vector<SurfaceFeature>& keyframeMap() const { return keyframe_map_; }
  // The last processed scan in its own frame: its k-strongest points after motion
  // compensation, and their surface points (empty with a matcher that does not use them).
  const RadarPoints& lastScanPoints() const { return points_; }
  const std::vector<SurfaceFeature>& lastScanFeatures() const { return features_; }
  const ScanMatcher& matcher() const { return *matcher_; }
  const OdometryConfig& config() const { return config_; }

 private:
  void addToMap(const Se2& pose);

  OdometryConfig config_;
  std::unique_ptr<ScanMatcher> matcher_;
  GridFeatureExtractor extractor_;
  RadarPoints points_;
  std::vector<SurfaceFeature> features_;
  Trajectory trajectory_;
  std::vector<SurfaceFeature> keyframe_map_;
  Se2 last_pose_, last_keyframe_;
  Se2 velocity_;  // motion per second in the sensor frame, from the last two poses
  double last_speed_mps_ = 0;
};

}  // namespace cfear
