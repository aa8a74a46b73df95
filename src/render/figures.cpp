#include "cfear/render/figures.h"

#include <cstdio>

#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/evaluation_input.h"
#include "cfear/io/cartesian_image.h"
#include "cfear/render/x_display.h"

namespace cfear::render {

StageTimes stageTimesOf(const std::vector<ScanReport>& reports) {
  StageTimes t;
  for (const ScanReport& r : reports) {
    t.filter_ms.push_back(r.filter_ms);
    t.compensation_ms.push_back(r.compensation_ms);
    t.features_ms.push_back(r.features_ms);
    t.registration_ms.push_back(r.registration_ms);
  }
  return t;
}

namespace {

// The drift of the estimate, when the ground truth has one pose per scan.
std::optional<DriftResult> driftOf(const FigureInputs& in) {
  if (!in.ground_truth || in.ground_truth->size() != in.estimate.size()) return std::nullopt;
  return kittiDrift(*in.ground_truth, in.estimate);
}

std::string whyNoDrift(const FigureInputs& in, const std::optional<DriftResult>& drift) {
  if (!in.ground_truth) return "no ground truth";
  if (!drift)
    return "the ground truth has " + std::to_string(in.ground_truth->size()) +
           " poses, the estimate " + std::to_string(in.estimate.size());
  if (!drift->segments.empty()) return "";
  char text[160];
  std::snprintf(text, sizeof text,
                "the ground-truth path is %.0f m, shorter than the drift metric's first 100 m "
                "segment",
                pathLength_m(*in.ground_truth));
  return text;
}

}  // namespace

std::string whyNoDriftFigure(const FigureInputs& in) { return whyNoDrift(in, driftOf(in)); }

std::vector<std::string> writeFigures(const FigureInputs& in, const std::filesystem::path& folder) {
  std::vector<std::string> written;
  // Poses the plots can place: VTK's tick placement hangs on axes at 1e300 m.
  if (in.estimate.empty()) throw Error("", "the trajectory holds no pose: nothing to draw");
  checkEvaluatedPoses(in.estimate, "estimate");
  if (in.ground_truth) checkEvaluatedPoses(*in.ground_truth, "ground truth");
  const EnsureXDisplay display;  // VTK 9.1 on Debian needs X, even offscreen
  std::string title = "Trajectory";
  const std::optional<DriftResult> drift = driftOf(in);
  if (drift) {
    char text[160];
    if (drift->segments.empty())
      std::snprintf(text, sizeof text, "Trajectory (%.0f m: too short for the drift metric)",
                    pathLength_m(*in.ground_truth));
    else
      std::snprintf(text, sizeof text, "Trajectory: drift %.2f %% / %.2f deg/100m",
                    drift->translation_percent, drift->rotation_deg_per_100m);
    title = text;
  }
  auto add = [&](const std::string& name) {
    written.push_back((folder / name).string());
    return written.back();
  };
  renderTrajectoryPlot(in.estimate, in.ground_truth ? &*in.ground_truth : nullptr, title,
                       add("trajectory.png"));
  if (whyNoDrift(in, drift).empty()) renderDriftPlot(*drift, add("drift.png"));
  if (in.times && !in.times->filter_ms.empty()) renderTimingPlot(*in.times, add("timing.png"));
  if (!in.keyframe_map.empty())
    renderKeyframeMap(in.keyframe_map, in.estimate, add("keyframe_map.png"));
  if (in.scan) {
    CartesianImageParams params;
    params.features = &in.scan_features;
    writeCartesianImage(*in.scan, add("scan_" + in.scan->name + ".jpg"),
                        params);  // a photo-like image: JPEG
  }
  return written;
}

}  // namespace cfear::render
