#pragma once
// CFEAR radar odometry, scan by scan (docs/method.md, steps 1-6), without any I/O:
// k-strongest filter, motion compensation with the previous motion, grid surface points,
// registration to the keyframe FIFO from a constant-velocity guess, a plausibility check
// that really falls back to the guess, and the keyframe rule. One pose per scan, at the scan
// timestamp (mid-sweep). The registration step is a ScanMatcher (scan_matcher.h): CFEAR's by
// default, or any other, such as the PCL baselines that cfear_compare runs through this very
// pipeline.
#include <array>
#include <functional>
#include <memory>

#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/radar_point.h"
#include "cfear/features/surface_feature.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/odometry/scan_matcher.h"
#include "cfear/odometry/scan_report.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"

/// CFEAR radar odometry: the radar core (no PCL), and the PCL classes under cfear/pcl/.
namespace cfear {

/// CFEAR radar odometry: give it the scans of one sequence in time order (process()), and it
/// returns a pose per scan. It holds the keyframes and reuses its buffers from scan to scan,
/// so it is not copyable.
///
/// Thread safety: none inside. One instance is used by one thread at a time (calls from
/// several threads need the caller's lock, as the Python module's); separate instances share
/// nothing and run in parallel (cfear_study and the lockstep runner do).
class RadarOdometry {
 public:
  /// With CFEAR's registration (config.registration). Throws cfear::Error for a configuration
  /// value outside its range (validateConfig, odometry/config_text.h).
  explicit RadarOdometry(const OdometryConfig& config);
  /// The same pipeline with another registration; config.registration is then unused. Throws
  /// cfear::Error for a null matcher or a configuration value outside its range.
  RadarOdometry(const OdometryConfig& config, std::unique_ptr<ScanMatcher> matcher);
  RadarOdometry(const RadarOdometry&) = delete;
  RadarOdometry& operator=(const RadarOdometry&) = delete;

  /// Processes the next scan and appends its pose to trajectory(). Throws cfear::Error if its
  /// timestamp does not increase, or for a scan validatePolarScan refuses.
  ScanReport process(const PolarScan& scan);
  /// One pose per processed scan, T_world_scan at the scan's timestamp; the first scan's is
  /// the identity.
  const Trajectory& trajectory() const { return trajectory_; }
  /// Receives each new keyframe's surface points, in the world frame.
  using KeyframeSink = std::function<void(const std::vector<SurfaceFeature>& world_features)>;
  /// Each new keyframe's surface points, in the world frame, go to `sink` as the keyframe is
  /// made (cfear_odometry appends them to keyframe_map.pcd), so that memory does not grow with
  /// the distance driven.
  void setKeyframeSink(KeyframeSink sink) { keyframe_sink_ = std::move(sink); }
  /// On request, the odometry also keeps every keyframe's surface points in memory (the
  /// keyframe map): some 30 MB per km driven, so only for short runs and figures.
  void keepKeyframeMap(bool keep) { keep_keyframe_map_ = keep; }
  /// The keyframe map so far; empty unless keepKeyframeMap(true) was called before processing.
  const std::vector<SurfaceFeature>& keyframeMap() const { return keyframe_map_; }
  /// The last processed scan in its own frame: its k-strongest points after motion
  /// compensation.
  const RadarPoints& lastScanPoints() const { return points_; }
  /// The last processed scan's surface points, in its own frame (empty with a matcher that
  /// does not use them).
  const std::vector<SurfaceFeature>& lastScanFeatures() const { return features_; }
  /// The registration in use: CFEAR's, or the one given to the constructor.
  const ScanMatcher& matcher() const { return *matcher_; }
  /// The configuration the odometry runs with.
  const OdometryConfig& config() const { return config_; }

 private:
  // The steps of process(), in order (docs/method.md, steps 1-6); each times itself into its
  // ScanReport field.
  void processSteps(const PolarScan& scan, ScanReport& report);
  double secondsSincePrevious(const PolarScan& scan) const;          // throws unless time increases
  void filterStrongest(const PolarScan& scan, ScanReport& report);   // 1
  void compensateMotion(const PolarScan& scan, ScanReport& report);  // 2
  void extractSurfacePoints(ScanReport& report);                     // 3
  MatcherScan matcherScanOf(const PolarScan& scan);
  void startAtIdentity(const MatcherScan& current, ScanReport& report);  // the first scan
  Se2 constantVelocityGuess(const Se2& previous, double dt) const;
  MatchResult registerScan(const MatcherScan& current, const Se2& guess,  // 4
                           ScanReport& report);
  // Speed and acceleration within the configured limits (NaN is not).
  bool isPlausible(const Se2& previous, const Se2& pose, double dt) const;
  Se2 acceptOrFallBack(const MatchResult& match, const Se2& previous,  // 5
                       const Se2& guess, double dt, ScanReport& report, bool& implausible) const;
  void advance(const MatchResult& match, const Se2& previous, double dt, ScanReport& report);
  bool shouldBecomeKeyframe(const ScanReport& report, bool implausible) const;  // 6
  void addKeyframe(const MatcherScan& current, ScanReport& report);
  void addToMap(const Se2& pose);

  OdometryConfig config_;
  std::unique_ptr<ScanMatcher> matcher_;
  GridFeatureExtractor extractor_;
  RadarPoints points_;
  KStrongestScratch filter_scratch_;  // the filter's buffers, kept between scans
  // The scan's azimuth peaks, made when the matcher first asks for them (MatcherScan::peaks).
  const RadarPoints& peaksOf(const PolarScan& scan);
  RadarPoints peaks_;
  AzimuthPeakScratch peak_scratch_;
  bool peaks_made_ = false;  // peaks_ holds the current scan's
  std::vector<SurfaceFeature> features_;
  Trajectory trajectory_;
  std::vector<SurfaceFeature> keyframe_map_, new_keyframe_;
  KeyframeSink keyframe_sink_;
  bool keep_keyframe_map_ = false;
  Se2 last_pose_, last_keyframe_;
  Se2 velocity_;  // motion per second in the sensor frame, from the last two poses
  double last_speed_mps_ = 0;
  // The velocities of the last scans whose pose the scene fixed (not a fallback, nothing
  // taken from the guess), for the guess after a weakly constrained scan.
  class RecentVelocities {
   public:
    void add(const Se2& v) {
      v_[next_] = v;
      next_ = (next_ + 1) % v_.size();
      count_ = std::min(count_ + 1, v_.size());
    }
    std::size_t count() const { return count_; }
    Se2 mean() const {
      Se2 m{0, 0, 0};
      for (std::size_t i = 0; i < count_; ++i) {
        m.x_m += v_[i].x_m / count_;
        m.y_m += v_[i].y_m / count_;
        m.yaw_rad += v_[i].yaw_rad / count_;
      }
      return m;
    }

   private:
    std::array<Se2, 4> v_{};
    std::size_t next_ = 0, count_ = 0;
  };
  RecentVelocities evidenced_;
  bool last_weak_ = false;        // the last scan's registration was weakly constrained
  double last_confidence_ = 1.0;  // the last scan's own (ScanReport::confidence)
};

}  // namespace cfear
