#pragma once
// Result figures rendered offscreen with VTK into PNG files (written atomically). Callers
// must hold a cfear::render::EnsureXDisplay while rendering (VTK 9.1 on Debian needs X).
#include <string>
#include <vector>

#include "cfear/eval/drift_metric.h"
#include "cfear/features/surface_feature.h"
#include "cfear/pose.h"

namespace cfear::render {

// Colours the figures use (RGB), also what the tests look for in the images.
constexpr unsigned char kGroundTruthRgb[3] = {228, 26, 28};
constexpr unsigned char kEstimateRgb[3] = {31, 100, 200};

// The estimated trajectory over the ground truth (if any), equal axes, start and end marked,
// a legend and `title` (e.g. the drift).
void renderTrajectoryPlot(const Trajectory& estimate, const Trajectory* ground_truth,
                          const std::string& title, const std::string& path, int width = 1000,
                          int height = 1000);

// Translation (%) and rotation (deg/100 m) drift against segment length.
void renderDriftPlot(const DriftResult& drift, const std::string& path, int width = 1000,
                     int height = 600);

struct StageTimes {
  std::vector<double> filter_ms, compensation_ms, features_ms, registration_ms;
};
// Time per scan along the sequence, stage by stage. The y axis shows the bulk (bulkRange of
// plot_scales.h: up to twice the totals' 90th percentile); the title says how many scans, up to
// what time, lie above it.
void renderTimingPlot(const StageTimes& times, const std::string& path, int width = 1200,
                      int height = 600);

// The keyframe map seen from above: surface points (world frame) with their normals, the
// trajectory, and a scale bar in metres at the lower left.
void renderKeyframeMap(const std::vector<SurfaceFeature>& features_world,
                       const Trajectory& trajectory, const std::string& path, int width = 1000,
                       int height = 1000);

// Accuracy against time per scan, one marker per method (cfear_compare): both axes are
// logarithmic, CFEAR's presets are drawn as circles and the other methods as squares, each in
// its own colour with its name in the legend, and the ticks are logTicks' (plot_scales.h).
// Methods without a finite positive error are left out.
struct MethodPoint {
  std::string name;
  double ms_per_scan = 0;
  double error = 0;  // drift % or mean pair error (m), as `error_label` says
  bool ours = false;
};
void renderAccuracyVsTime(const std::vector<MethodPoint>& methods, const std::string& error_label,
                          const std::string& title, const std::string& path, int width = 1100,
                          int height = 700);

// A measure against one parameter, one line with markers per series (a study's drift against
// a swept parameter). `x_labels`, if not empty, names the ticks at x = 0, 1, ... (values that
// are not numbers); x values that are all whole numbers (an integer parameter) get whole-number
// ticks only. Series without points are left out.
struct LineSeries {
  std::string name;
  std::vector<double> x, y;
};
void renderLinePlot(const std::vector<LineSeries>& series, const std::vector<std::string>& x_labels,
                    const std::string& x_title, const std::string& y_title,
                    const std::string& title, const std::string& path, int width = 1000,
                    int height = 650);

}  // namespace cfear::render
