#pragma once
// The result figures of a run, shared by cfear_odometry --render and cfear_render.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"
#include "cfear/render/plots.h"

namespace cfear::cli {

struct FigureInputs {
  Trajectory estimate;
  std::optional<Trajectory> ground_truth;
  std::optional<render::StageTimes> times;
  std::vector<SurfaceFeature> keyframe_map;  // world frame
  const PolarScan* scan = nullptr;           // one scan to draw, with its surface points
  std::vector<SurfaceFeature> scan_features;
};

// Writes trajectory.png, drift.png, timing.png, keyframe_map.png and scan_<name>.jpg (those
// the inputs allow) into `folder`; returns the files written. Starts Xvfb if needed.
std::vector<std::string> writeFigures(const FigureInputs& in, const std::filesystem::path& folder);

}  // namespace cfear::cli
