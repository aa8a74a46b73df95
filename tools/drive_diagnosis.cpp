#include "drive_diagnosis.h"

#include <cmath>
#include <filesystem>

#include "cfear/features/k_strongest.h"
#include "cfear/odometry/cfear_matcher.h"
#include "cfear/odometry/radar_odometry.h"
#ifdef CFEAR_WITH_RENDER
#include "cfear/render/match_figure.h"
#include "cfear/render/x_display.h"
#endif

namespace cfear::diagnose {

namespace {

// A return counts as traffic within this distance of a vehicle's box: the range response
// spreads an echo over half a metre behind it.
constexpr double kTrafficMargin_m = 1.0;

double pathLength(const Trajectory& t) {
  double length = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    length += (t[i].pose.block<2, 1>(0, 3) - t[i - 1].pose.block<2, 1>(0, 3)).norm();
  return length;
}

}  // namespace

Result run(const Options& options, const std::function<void(std::size_t, std::size_t)>& progress) {
  const sim::SimulatedSequence sequence(options.sim);
  const sim::RadarSimulator& simulator = sequence.simulator();
  auto owned = std::make_unique<CfearMatcher>(options.config.registration);
  CfearMatcher& matcher = *owned;
  RadarOdometry odometry(options.config, std::move(owned));
  // The final association of each registration: the scan's matched surface points, and the
  // keyframes' surface points in the world as they were when it ran.
  std::vector<Correspondence> matches;
  std::vector<Eigen::Vector2d> keyframe_world;
  matcher.setIterationCallback([&](const Se2&, const std::vector<Correspondence>& c) {
    matches = c;
    keyframe_world.clear();
    for (const auto& kf : matcher.keyframes())
      for (const SurfaceFeature& f : kf->features())
        keyframe_world.push_back(kf->pose().rotation() * f.mean + kf->pose().translation());
  });
#ifdef CFEAR_WITH_RENDER
  std::unique_ptr<render::EnsureXDisplay> display;
  if (!options.figure_folder.empty() && !options.figure_scans.empty())
    display = std::make_unique<render::EnsureXDisplay>();
#endif
  Result result;
  const std::size_t n = sequence.size();
  const std::int64_t t0_us = simulator.scanTimestamp_us(0);
  std::size_t points = 0, on_traffic = 0, pairs = 0, pairs_on_traffic = 0;
  std::vector<char> low_confidence;
  RadarPoints raw;
  for (std::size_t i = 0; i < n; ++i) {
    const PolarScan scan = sequence.read(i);
    matches.clear();
    const ScanReport report = odometry.process(scan);
    result.fallbacks += report.fallback;
    result.degenerate += report.reason == StopReason::kDegenerate;
    result.slid += matcher.lastSlide().found;
    const RegistrationResult& reg = matcher.lastResult();
    result.weak +=
        i > 0 &&
        (reg.reason == StopReason::kDegenerate ||
         (reg.converged && reg.normal_spread < options.config.registration.slide_max_spread));
    low_confidence.push_back(report.lowConfidence());
    // Which of the scan's returns lie on traffic: each k-strongest point where the sensor
    // really was when its azimuth was measured (the odometry's points, same order, are
    // motion-compensated).
    kStrongestPoints(scan, options.config.filter, raw);
    std::vector<char> traffic(raw.size(), 0);
    for (std::size_t p = 0; p < raw.size(); ++p) {
      const std::int64_t t_us = scan.timestamp_us + std::llround(1e6 * raw[p].time_offset_s);
      const Se2 pose = simulator.poseAt(t_us);
      const Eigen::Vector2d world =
          pose.rotation() * Eigen::Vector2d(raw[p].x_m, raw[p].y_m) + pose.translation();
      traffic[p] = simulator.onVehicle(world, t_us, kTrafficMargin_m);
      on_traffic += traffic[p];
    }
    points += raw.size();
    // A surface point is traffic when most of the points within its radius are.
    const RadarPoints& compensated = odometry.lastScanPoints();
    const std::vector<SurfaceFeature>& features = odometry.lastScanFeatures();
    const double r2 =
        options.config.features.grid_resolution_m * options.config.features.grid_resolution_m;
    std::vector<char> feature_traffic(features.size(), 0), matched(features.size(), 0);
    for (std::size_t f = 0; f < features.size(); ++f) {
      std::size_t near = 0, near_traffic = 0;
      for (std::size_t p = 0; p < compensated.size() && p < traffic.size(); ++p) {
        const double dx = compensated[p].x_m - features[f].mean.x();
        const double dy = compensated[p].y_m - features[f].mean.y();
        if (dx * dx + dy * dy > r2) continue;
        ++near;
        near_traffic += traffic[p];
      }
      feature_traffic[f] = 2 * near_traffic > near;
    }
    for (const Correspondence& c : matches) {
      if (c.source < 0 || static_cast<std::size_t>(c.source) >= features.size()) continue;
      matched[c.source] = 1;
      ++pairs;
      pairs_on_traffic += feature_traffic[c.source];
    }
    if (!options.figure_folder.empty() &&
        std::find(options.figure_scans.begin(), options.figure_scans.end(), i) !=
            options.figure_scans.end()) {
#ifdef CFEAR_WITH_RENDER
      render::MatchFigure figure;
      const Se2 truth = between(simulator.poseAt(t0_us), simulator.poseAt(scan.timestamp_us));
      const Se2 step_truth =
          i > 0 ? between(between(simulator.poseAt(t0_us),
                                  simulator.poseAt(simulator.scanTimestamp_us(i - 1))),
                          truth)
                : Se2{};
      const Se2 step_estimate = i > 0 ? between(Se2::fromMatrix(odometry.trajectory()[i - 1].pose),
                                                Se2::fromMatrix(odometry.trajectory()[i].pose))
                                      : Se2{};
      char title[200];
      std::snprintf(
          title, sizeof title, "scan %zu: moved %.2f m, estimated %.2f m (%s%s), confidence %.2f",
          i, std::hypot(step_truth.x_m, step_truth.y_m),
          std::hypot(step_estimate.x_m, step_estimate.y_m), stopReasonName(report.reason).c_str(),
          matcher.lastSlide().found ? ", slid"
          : report.fallback         ? ", fallback"
                                    : "",
          report.confidence);
      figure.title = title;
      figure.keyframe_features = keyframe_world;
      const Se2& pose = report.pose;
      for (const RadarPoint& p : compensated)
        figure.scan_points.push_back(pose.rotation() * Eigen::Vector2d(p.x_m, p.y_m) +
                                     pose.translation());
      figure.scan_points_traffic = traffic;
      for (const SurfaceFeature& f : features)
        figure.scan_features.push_back(pose.rotation() * f.mean + pose.translation());
      figure.features_matched = matched;
      figure.features_traffic = feature_traffic;
      figure.centre = pose.translation();
      const std::string path = (std::filesystem::path(options.figure_folder) /
                                ("match_scan_" + std::to_string(i) + ".png"))
                                   .string();
      render::renderMatchFigure(figure, path);
      result.figures.push_back(path);
#else
      throw Error("", "figures: this build has no VTK rendering");
#endif
    }
    if (progress) progress(i + 1, n);
  }
  const Trajectory& estimate = odometry.trajectory();
  const Trajectory& truth = *sequence.groundTruth();
  result.scans = n;
  result.accuracy = accuracyOf(estimate, truth);
  const std::vector<char> gross = grossPairs(estimate, truth);
  for (std::size_t i = 20; i < gross.size(); ++i) result.gross_after_20 += gross[i] != 0;
  result.confidence = flagDetection(low_confidence, gross, 1);
  result.traffic_points = points ? static_cast<double>(on_traffic) / points : 0.0;
  result.traffic_matches = pairs ? static_cast<double>(pairs_on_traffic) / pairs : 0.0;
  const double true_length = pathLength(truth);
  result.path_ratio = true_length > 0 ? pathLength(estimate) / true_length : 0.0;
  return result;
}

}  // namespace cfear::diagnose
