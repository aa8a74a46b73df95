#pragma once
// One plain configuration for the whole odometry pipeline, and the published presets
// (docs/method.md, "Published configurations").
#include <string>
#include <vector>

#include "cfear/dataset_kind.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/surface_feature.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

/// Every setting of the odometry pipeline (RadarOdometry, docs/method.md steps 1-6). Start
/// from presetConfig(): a default-constructed one is labelled cfear-ctf-s10 but is not that
/// preset (its registration has coarse_to_fine off). Each member, and each member of its
/// parts, is a key of the configuration files under its own name (odometry/config_text.h);
/// RadarOdometry's constructor throws cfear::Error for a value outside the range given here.
struct OdometryConfig {
  /// The published configuration these values started from (presetConfig() sets it, config.txt
  /// starts with it): a label only, changing it changes no value.
  std::string preset = "cfear-ctf-s10";
  KStrongestParams filter;  ///< the k-strongest filter (step 1): k, z_min, min_distance
  /// The points a weakly constrained scan slides along (slide_along.h): each azimuth's
  /// strongest peaks (0 peaks per azimuth: the k-strongest points instead). Their z_min and
  /// min_distance_m are not used: the odometry takes the filter's.
  AzimuthPeakParams slide_points;
  /// Undistorts each scan with the previous motion (step 2, docs/method.md M2); on in every
  /// preset.
  bool motion_compensation = true;
  SurfaceFeatureParams features;  ///< the surface points (step 3): grid r, min points, weights
  /// The registration (step 4): cost, loss, schedule, regularization; unused when RadarOdometry
  /// is given another ScanMatcher.
  RegistrationParams registration;
  int max_keyframes = 10;  ///< FIFO size s ("submap size"), the keyframes registered to; [1, 1000]
  /// A scan farther than this from the last keyframe (m, [0, 1000]) ...
  double keyframe_distance_m = 1.5;
  /// ... or turned more than this from it (degrees, [0, 180]) becomes a keyframe (step 6).
  double keyframe_angle_deg = 5.0;
  /// A registration implying a faster speed (m/s, (0, 1000]) is implausible: the scan falls
  /// back to the guess (step 5, ScanReport::fallback).
  double max_speed_mps = 200.0;
  /// Likewise a speed that changed faster than this from the previous scan's (m/s^2,
  /// (0, 10000]).
  double max_acceleration_mps2 = 200.0;
};

/// "cfear-1", "cfear-2", "cfear-3", "cfear-3-p2d", "cfear-ctf", "cfear-ctf-s10". Dataset
/// specifics: z_min 70 for CFEAR-1/2 on MulRan, regularization 1.0 on Boreas for the P2D
/// presets. RADIATE takes Oxford's values: the same CTS350-X, and the dataset differences (576
/// bins of 0.173611 m, 100 m) are in the scans, not the parameters; the 2.5 m minimum distance
/// also skips RADIATE's bright near field (its first 11 bins, 1.9 m). Throws cfear::Error for
/// an unknown name.
OdometryConfig presetConfig(const std::string& name, DatasetKind dataset = DatasetKind::kOxford);
/// The names presetConfig() takes, in the order above.
std::vector<std::string> presetNames();

}  // namespace cfear
