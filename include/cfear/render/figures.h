#pragma once
// The result figures of an odometry run, as cfear_odometry --render and cfear_render draw them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/odometry/scan_report.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"
#include "cfear/render/plots.h"

namespace cfear::render {

struct FigureInputs {
  Trajectory estimate;
  std::optional<Trajectory> ground_truth;
  std::optional<StageTimes> times;
  std::vector<SurfaceFeature> keyframe_map;  // world frame
  const PolarScan* scan = nullptr;           // one scan to draw, with its surface points
  std::vector<SurfaceFeature> scan_features;
};

// The stage times of a run's per-scan reports (scans.csv), for the timing plot.
StageTimes stageTimesOf(const std::vector<ScanReport>& reports);

// Why writeFigures draws no drift.png for `in`, in a few words ("no ground truth", "the
// ground-truth path is 60 m, shorter than the drift metric's first 100 m segment"); empty
// when it draws one.
std::string whyNoDriftFigure(const FigureInputs& in);

// Writes trajectory.png, drift.png, timing.png, keyframe_map.png and scan_<name>.jpg (those
// the inputs allow) into `folder`; returns the files written. Starts Xvfb if needed.
std::vector<std::string> writeFigures(const FigureInputs& in, const std::filesystem::path& folder);

}  // namespace cfear::render
