// cfear_odometry: CFEAR radar odometry on a dataset folder (Oxford, Boreas, MulRan) or a
// simulated drive. Writes the trajectory (KITTI, TUM, Boreas benchmark), a per-scan CSV,
// the configuration used and, with ground truth, the drift. The next scan is decoded while
// the current one is registered; Ctrl-C stops cleanly and keeps every pose computed so far.
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"
#include "figures.h"
#include "median.h"
#include "progress.h"

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage = R"(usage: cfear_odometry <dataset folder> [options]
       cfear_odometry --simulate SCENE [--length-m M | --trajectory CSV] [options]

options:
  --out FOLDER        results folder (default results/<sequence>)
  --preset NAME       cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf, cfear-ctf-s10 (default)
  --config FILE       'key = value' lines (as written to config.txt) applied over the preset
  --set K=V[,K=V]     parameters applied last, e.g. --set keyframes=4,z_min=70
  --dataset NAME      auto (default), oxford, boreas, mulran
  --simulate SCENE    urban, suburban, highway, forest, corridor (an Oxford CTS350-X drive)
  --length-m M        simulated drive length (default 2000)
  --trajectory CSV    simulated drive along a real Oxford radar_odometry.csv
  --seed N            simulation seed (default 7)
  --max-scans N       stop after N scans
  --render            also draw the figures (trajectory, drift, timing, keyframe map, one
                      scan) offscreen with VTK; a private Xvfb is started if there is no display
  --force             overwrite results in a non-empty folder
  --quiet             no progress output
  --help              this text

Writes to the results folder: trajectory_kitti.txt, trajectory.tum, <sequence>.txt (Boreas
benchmark format), scans.csv (one row per scan), config.txt and, with ground truth,
ground_truth_kitti.txt and drift.txt; keyframe_map.pcd holds every keyframe's surface
points in the world frame (cfear::PointSurface).
)";

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv,
                              {"--out", "--preset", "--config", "--set", "--dataset", "--simulate",
                               "--length-m", "--trajectory", "--seed", "--max-scans"},
                              {"--force", "--quiet", "--render", "--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  const bool simulated = args.has("--simulate");
  if (args.positional().size() != (simulated ? 0u : 1u))
    throw cfear::Error("", simulated ? "--simulate takes no dataset folder"
                                     : "expected one dataset folder (see --help)");

  std::unique_ptr<cfear::ScanSequence> sequence;
  std::string name;
  if (simulated) {
    cfear::sim::SimulationParams sim;
    sim.scene = cfear::sim::sceneFromName(args.text("--simulate", "urban"));
    sim.length_m = args.number("--length-m", 2000.0);
    if (!(sim.length_m > 0)) throw cfear::Error("", "--length-m must be positive");
    sim.trajectory_csv = args.text("--trajectory", "");
    sim.seed = static_cast<std::uint32_t>(std::max(0, args.integer("--seed", 7)));
    sequence = std::make_unique<cfear::sim::SimulatedSequence>(sim);
    name = "sim_" + cfear::sim::sceneName(sim.scene);
  } else {
    sequence = cfear::openScanSequence(args.positional()[0],
                                       cfear::datasetKindFromName(args.text("--dataset", "auto")));
    name = fs::path(args.positional()[0]).lexically_normal().filename().string();
    if (name.empty() || name == ".") name = "sequence";
  }
  cfear::OdometryConfig config =
      cfear::presetConfig(args.text("--preset", "cfear-ctf-s10"), sequence->kind());
  if (args.has("--config")) {
    const std::string path = args.text("--config", "");
    std::ifstream in(path);
    if (!in) throw cfear::Error(path, "cannot open configuration file");
    std::stringstream text;
    text << in.rdbuf();
    cfear::applyConfigText(text.str(), path, config);
  }
  if (args.has("--set")) {
    std::stringstream list(args.text("--set", ""));
    for (std::string item; std::getline(list, item, ',');) {
      const auto eq = item.find('=');
      if (eq == std::string::npos)
        throw cfear::Error("", "--set needs key=value, got '" + item + "'");
      cfear::setConfigValue(config, item.substr(0, eq), item.substr(eq + 1));
    }
  }
  const int max_scans = args.integer("--max-scans", 0);
  if (args.has("--max-scans") && max_scans < 1)
    throw cfear::Error("", "--max-scans must be at least 1");
  const std::size_t n =
      max_scans > 0 ? std::min<std::size_t>(max_scans, sequence->size()) : sequence->size();

  const fs::path out(args.text("--out", "results/" + name));
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_empty(out, ec) && !args.has("--force"))
    throw cfear::Error(out.string(), "results folder is not empty (use --force to overwrite)");
  fs::create_directories(out, ec);
  if (ec) throw cfear::Error(out.string(), "cannot create folder (" + ec.message() + ")");

  // Per-scan rows are flushed as they come, into a file renamed when the run ends.
  const fs::path csv_final = out / "scans.csv";
  cfear::AtomicFile csv_file(csv_final.string());
  std::ofstream csv(csv_file.tempPath());
  if (!csv) throw cfear::Error(csv_final.string(), "cannot create file");
  csv << "timestamp_us,x_m,y_m,yaw_rad,points,features,filter_ms,compensation_ms,features_ms,"
         "registration_ms,"
         "outer_iterations,inner_iterations,correspondences,stop_reason,fallback,keyframe\n";

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::RadarOdometry odometry(config);
  cfear::cli::Progress progress(n, "odometry", args.has("--quiet"));
  std::vector<double> t_filter, t_comp, t_feat, t_reg, t_total;
  std::size_t fallbacks = 0, degenerate = 0, keyframes = 0;
  // Decode scan i+1 on another thread while scan i is processed.
  std::future<cfear::PolarScan> next =
      std::async(std::launch::async, [&] { return sequence->read(0); });
  std::size_t done = 0;
  cfear::PolarScan shown_scan;  // the scan drawn with --render: the middle one
  std::vector<cfear::SurfaceFeature> shown_features;
  for (std::size_t i = 0; i < n && !g_interrupted; ++i) {
    cfear::PolarScan scan = next.get();
    if (i + 1 < n) next = std::async(std::launch::async, [&, i] { return sequence->read(i + 1); });
    const cfear::ScanReport r = odometry.process(scan);
    if (args.has("--render") && i == n / 2) {
      shown_scan = scan;
      shown_features = odometry.lastScanFeatures();
    }
    char row[512];
    std::snprintf(row, sizeof row,
                  "%lld,%.6f,%.6f,%.8f,%d,%d,%.4f,%.4f,%.4f,%.4f,%d,%d,%d,%s,%d,%d\n",
                  static_cast<long long>(r.timestamp_us), r.pose.x_m, r.pose.y_m, r.pose.yaw_rad,
                  r.points, r.features, r.filter_ms, r.compensation_ms, r.features_ms,
                  r.registration_ms, r.outer_iterations, r.inner_iterations, r.correspondences,
                  cfear::stopReasonName(r.reason).c_str(), r.fallback, r.keyframe);
    csv << row << std::flush;
    t_filter.push_back(r.filter_ms), t_comp.push_back(r.compensation_ms),
        t_feat.push_back(r.features_ms);
    t_reg.push_back(r.registration_ms), t_total.push_back(r.totalMs());
    fallbacks += r.fallback;
    degenerate += r.reason == cfear::StopReason::kDegenerate;
    keyframes += r.keyframe;
    progress.update(++done);
  }
  if (next.valid()) next.wait();
  progress.finish();
  csv.close();
  csv_file.commit();

  // Final files, each written atomically, with every pose computed (also after Ctrl-C).
  const cfear::Trajectory& est = odometry.trajectory();
  cfear::writeTrajectory((out / "trajectory_kitti.txt").string(), est,
                         cfear::TrajectoryFormat::kKitti);
  cfear::writeTrajectory((out / "trajectory.tum").string(), est, cfear::TrajectoryFormat::kTum);
  cfear::Trajectory boreas = est;  // the Boreas benchmark names scans by their file stamps
  for (std::size_t i = 0; i < boreas.size(); ++i)
    boreas[i].timestamp_us = sequence->entry(i).name_stamp_us;
  cfear::writeTrajectory((out / (name + ".txt")).string(), boreas,
                         cfear::TrajectoryFormat::kBoreas);
  cfear::writeTextFileAtomically((out / "config.txt").string(), [&](std::ostream& o) {
    o << "# cfear_odometry configuration (read back with --config)\n"
      << cfear::configToText(config);
  });
  std::string drift_line = "no ground truth";
  if (sequence->groundTruth()) {
    const cfear::Trajectory gt(sequence->groundTruth()->begin(),
                               sequence->groundTruth()->begin() + est.size());
    cfear::writeTrajectory((out / "ground_truth_kitti.txt").string(), gt,
                           cfear::TrajectoryFormat::kKitti);
    const cfear::DriftResult drift = cfear::kittiDrift(gt, est);
    char text[256];
    if (drift.segments.empty())
      std::snprintf(text, sizeof text,
                    "no drift: the ground-truth path (%.1f m) is shorter than 100 m",
                    cfear::pathLength_m(gt));
    else
      std::snprintf(
          text, sizeof text,
          "drift %.2f %% / %.2f deg/100m over %zu segments (KITTI, 100-800 m, every 10th frame)",
          drift.translation_percent, drift.rotation_deg_per_100m, drift.segments.size());
    drift_line = text;
    cfear::writeTextFileAtomically((out / "drift.txt").string(), [&](std::ostream& o) {
      o << "translation_percent " << drift.translation_percent << "\nrotation_deg_per_100m "
        << drift.rotation_deg_per_100m << "\nsegments " << drift.segments.size() << "\n";
    });
  }
  {
    pcl::PointCloud<cfear::PointSurface> map;
    for (const auto& f : odometry.keyframeMap()) {
      cfear::PointSurface p;
      cfear::toPointSurface(f, p);
      map.push_back(p);
    }
    cfear::AtomicFile file((out / "keyframe_map.pcd").string());
    if (map.empty() || pcl::io::savePCDFileBinary(file.tempPath(), map) != 0)
      throw cfear::Error((out / "keyframe_map.pcd").string(), "cannot write PCD file");
    file.commit();
  }
  if (args.has("--render")) {
    cfear::cli::FigureInputs figures;
    figures.estimate = est;
    if (sequence->groundTruth())
      figures.ground_truth = cfear::Trajectory(sequence->groundTruth()->begin(),
                                               sequence->groundTruth()->begin() + est.size());
    figures.times = cfear::render::StageTimes{t_filter, t_comp, t_feat, t_reg};
    figures.keyframe_map = odometry.keyframeMap();
    if (!shown_scan.intensity.empty()) {
      figures.scan = &shown_scan;
      figures.scan_features = shown_features;
    }
    for (const auto& f : cfear::cli::writeFigures(figures, out))
      std::printf("cfear_odometry: wrote %s\n", f.c_str());
  }
  // Zero rather than NaN when interrupted before the first scan.
  auto median = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : cfear::cli::medianOf(v);
  };
  const double total_median = median(t_total);
  std::printf("\ncfear_odometry: %s, %s, %zu of %zu scans%s\n", name.c_str(), config.preset.c_str(),
              done, n, g_interrupted ? " (interrupted)" : "");
  std::printf("| stage | median ms per scan |\n| --- | --- |\n");
  std::printf(
      "| k-strongest filter | %.3f |\n| motion compensation | %.3f |\n| surface points | %.3f |\n",
      median(t_filter), median(t_comp), median(t_feat));
  std::printf("| registration | %.3f |\n| total (decoding excluded) | %.3f (%.0f Hz) |\n",
              median(t_reg), total_median, total_median > 0 ? 1000.0 / total_median : 0.0);
  std::printf("keyframes %zu, fallbacks to the guess %zu (degenerate %zu), wall time %.1f s\n",
              keyframes, fallbacks, degenerate, progress.elapsed_s());
  std::printf("%s\nresults in %s\n", drift_line.c_str(), out.string().c_str());
  return g_interrupted ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_odometry", run, argc, argv); }
