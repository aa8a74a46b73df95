#pragma once
// One plain configuration for the whole odometry pipeline, and the published presets
// (docs/method.md, "Published configurations").
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/surface_feature.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

struct OdometryConfig {
  std::string preset = "cfear-ctf-s10";
  KStrongestParams filter;  // k, z_min, min_distance
  // The points a weakly constrained scan slides along (slide_along.h): each azimuth's
  // strongest peaks (0 peaks per azimuth: the k-strongest points instead)
  AzimuthPeakParams slide_points;
  bool motion_compensation = true;
  SurfaceFeatureParams features;     // grid r, min points, intensity weights
  RegistrationParams registration;   // cost, loss, schedule, regularization
  int max_keyframes = 10;            // FIFO size s ("submap size")
  double keyframe_distance_m = 1.5;  // a scan farther than this from the last keyframe ...
  double keyframe_angle_deg = 5.0;   // ... or turned more than this becomes a keyframe
  double max_speed_mps = 200.0;      // implausible results fall back to the guess
  double max_acceleration_mps2 = 200.0;
};

// "cfear-1", "cfear-2", "cfear-3", "cfear-3-p2d", "cfear-ctf", "cfear-ctf-s10". Dataset
// specifics: z_min 70 for CFEAR-1/2 on MulRan, regularization 1.0 on Boreas for the P2D
// presets. RADIATE takes Oxford's values: the same CTS350-X, and the dataset differences (576
// bins of 0.173611 m, 100 m) are in the scans, not the parameters; the 2.5 m minimum distance
// also skips RADIATE's bright near field (its first 11 bins, 1.9 m). Throws cfear::Error for
// an unknown name.
OdometryConfig presetConfig(const std::string& name, DatasetKind dataset = DatasetKind::kOxford);
std::vector<std::string> presetNames();

}  // namespace cfear
