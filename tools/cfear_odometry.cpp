// cfear_odometry: CFEAR radar odometry on a dataset folder (Oxford, Boreas, MulRan, RADIATE), a ROS
// bag or a simulated drive. Writes the trajectory (KITTI, TUM, Boreas benchmark), a per-scan CSV,
// the configuration used and, with ground truth, the drift. Scans are decoded ahead on worker
// threads while the current one is registered; Ctrl-C stops cleanly and keeps every pose
// computed so far.
#include <csignal>
#include <cstdio>
#include <iostream>

#include "bag_flags.h"
#include "cfear/datasets/bag_writer.h"
#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/staged_folder.h"
#include "cfear/io/surface_pcd_stream.h"
#include "cfear/odometry/config_text.h"
#include "cfear/run/input_spec.h"
#include "cfear/run/lockstep.h"
#include "cfear/run/run_results.h"
#include "cli_args.h"
#include "progress.h"
#include "run_summary.h"
#ifdef CFEAR_WITH_RENDER
#include "cfear/render/figures.h"
#endif

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage =
    R"(usage: cfear_odometry <dataset folder> [options]
       cfear_odometry <recording.bag | recording.db3> [--topic T] [--gt-topic T] [options]
       cfear_odometry --simulate SCENE [--length-m M | --trajectory FILE[@NAME]] [options]

options:
  --out FOLDER        results folder (default results/<sequence>)
  --preset NAME       cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf, cfear-ctf-s10 (default)
  --config FILE       'key = value' lines (as written to config.txt) applied over the preset
  --set K=V[,K=V]     parameters applied last, e.g. --set max_keyframes=4,z_min=70
  --dataset NAME      auto (default), oxford, boreas, mulran, radiate, bag; for a bag, the
                      dataset whose radar recorded it (its resolution, spin and presets; the
                      default reads a bag as an Oxford CTS350-X)
)" CFEAR_BAG_FLAGS
    R"(  --out-bag NAME      also write the estimate as a ROS bag NAME (odometry.bag or .db3) in the
                      results folder: nav_msgs/Odometry on /cfear/odometry and /tf
  --simulate SCENE    urban, suburban, highway (the stress test), forest, corridor, motorway
                      (a realistic one) (an Oxford CTS350-X drive)
  --length-m M        simulated drive length (default 2000)
  --trajectory FILE[@NAME]
                      simulated drive along a real route, scan k at the route's pose k: an
                      Oxford radar_odometry.csv, a Boreas applanix/radar_poses.csv, KITTI
                      poses (12 numbers a line, one pose per 4 Hz radar frame, e.g. the seed
                      paper's job_N/gt/01.txt) or a Boreas benchmark file (a timestamp and 12
                      numbers); results go to results/sim_along_NAME (without @NAME: the file
                      stem; <D>/job_N/gt/01.txt gives <D>_job_N, <seq>/applanix/radar_poses.csv
                      gives <seq>)
  --seed N            simulation seed (default 7)
  --max-scans N       stop after N scans
  --decode-threads N  threads decoding scans ahead of the odometry (default: the cores but
                      one, within 2-8); the results do not depend on it
  --render            also draw the figures (trajectory, drift, timing, keyframe map, one
                      scan) offscreen with VTK; a private Xvfb is started if there is no display
  --force             overwrite results in a non-empty folder
  --quiet             no progress output
  --help, -h          this text
  --version           the library version

Writes to the results folder (all at once when the run ends, also after Ctrl-C):
trajectory_kitti.txt, trajectory.tum, <sequence>.txt (Boreas benchmark format), scans.csv
(one row per scan), config.txt and, with ground truth, ground_truth_kitti.txt and drift.txt;
keyframe_map.pcd holds every keyframe's surface points in the world frame (cfear::PointSurface),
written as keyframes are made; status.txt says whether the run completed or was interrupted.
While the run goes on, its files are in <results folder>.partial.<host>.<pid>.
)";

cfear::InputSpec inputOf(const cfear::cli::Args& args) {
  // Flags that would be ignored are refused: the run would not be the one asked for.
  if (args.has("--simulate") && args.has("--dataset"))
    throw cfear::Error("", "--dataset names a folder's layout; --simulate takes none");
  if (args.has("--trajectory") && args.has("--length-m"))
    throw cfear::Error("", "--trajectory sets the drive; --length-m cannot be given with it");
  for (const char* flag : {"--length-m", "--trajectory", "--seed"})
    if (!args.has("--simulate") && args.has(flag))
      throw cfear::Error("", std::string(flag) + " is for --simulate");
  if (!args.has("--simulate")) {
    if (args.positional().size() != 1)
      throw cfear::Error("", "expected one dataset folder (see --help)");
    cfear::InputSpec spec = cfear::folderInput(
        args.positional()[0], cfear::datasetKindFromName(args.text("--dataset", "auto")));
    cfear::cli::applyBagFlags(args, spec);
    return spec;
  }
  for (const char* flag : {"--topic", "--gt-topic"})
    if (args.has(flag)) throw cfear::Error("", std::string(flag) + " is for a ROS bag input");
  if (!args.positional().empty()) throw cfear::Error("", "--simulate takes no dataset folder");
  cfear::sim::SimulationParams sim;
  sim.scene = cfear::sim::sceneFromName(args.text("--simulate", "urban"));
  sim.length_m = args.number("--length-m", 2000.0);
  if (!(sim.length_m > 0)) throw cfear::Error("", "--length-m must be positive");
  if (args.has("--trajectory"))
    cfear::setSimulationRoute(sim, args.text("--trajectory", ""), "--trajectory");
  sim.seed = args.seed();
  return cfear::simulatedInput(sim);
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage,
                              {"--out", "--preset", "--config", "--set", "--dataset", "--simulate",
                               "--length-m", "--trajectory", "--seed", "--max-scans",
                               "--decode-threads", "--topic", "--gt-topic", "--out-bag"},
                              {"--force", "--quiet", "--render"});
  if (args.helpShown()) return 0;
#ifndef CFEAR_WITH_RENDER
  if (args.has("--render")) throw cfear::Error("", "--render: this build has no VTK rendering");
#endif
  const cfear::OpenedInput input = cfear::openInput(inputOf(args));
  const cfear::ScanSequence& sequence = *input.sequence;
  cfear::ConfigSources sources;
  sources.preset = args.text("--preset", "cfear-ctf-s10");
  sources.dataset = sequence.kind();
  sources.config_file = args.text("--config", "");
  sources.overrides = args.text("--set", "");
  for (const char* flag : {"--config", "--set"})  // an empty value would change nothing
    if (args.has(flag) && args.text(flag, "").empty())
      throw cfear::Error("", std::string(flag) + " needs a value");
  std::vector<std::string> notices;
  const cfear::OdometryConfig config = cfear::layeredConfig(sources, &notices);
  for (const auto& notice : notices) cfear::cli::say(notice);
  const int max_scans = args.integer("--max-scans", 0);
  if (args.has("--max-scans") && max_scans < 1)
    throw cfear::Error("", "--max-scans must be at least 1");
  const std::size_t n =
      max_scans > 0 ? std::min<std::size_t>(max_scans, sequence.size()) : sequence.size();
  const int decode_threads = args.integer("--decode-threads", 0);
  if (args.has("--decode-threads") && decode_threads < 1)
    throw cfear::Error("", "--decode-threads must be at least 1");

  const std::string out_bag = args.text("--out-bag", "");
  const std::string out_bag_extension = std::filesystem::path(out_bag).extension().string();
  if (args.has("--out-bag") && (out_bag.find('/') != std::string::npos || out_bag[0] == '.' ||
                                (out_bag_extension != ".bag" && out_bag_extension != ".db3")))
    throw cfear::Error("",
                       "--out-bag takes a file name in the results folder ending in .bag or "
                       ".db3, not '" +
                           out_bag + "'");
  if (out_bag_extension == ".bag" && !cfear::haveRos1Bags())
    throw cfear::Error("", "--out-bag " + out_bag + ": this build has no ROS 1 bags (write .db3)");

  cfear::StagedFolder output(args.text("--out", "results/" + input.label), args.has("--force"));
  cfear::cli::noteLeftovers(output);
  const auto stage = output.begin();
  cfear::ScanReportCsvWriter csv((stage / "scans.csv").string());
  cfear::SurfacePcdStream keyframe_map((stage / "keyframe_map.pcd").string());
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::RadarOdometry odometry(config);
  odometry.setKeyframeSink([&](const auto& features) { keyframe_map.append(features); });
  odometry.keepKeyframeMap(args.has("--render"));  // the figure draws it
  cfear::LockstepRun run;
  run.odometry = &odometry;
  cfear::cli::Progress progress(n, "odometry", args.has("--quiet"));
  cfear::PolarScan shown_scan;  // the scan drawn with --render: the middle one
  std::vector<cfear::SurfaceFeature> shown_features;
  cfear::LockstepHooks hooks;
  hooks.decode_threads = static_cast<std::size_t>(decode_threads);  // 0: the default
  hooks.should_stop = [] { return g_interrupted != 0; };
  hooks.after_scan = [&](std::size_t i, const cfear::PolarScan& scan) {
    if (run.failure) std::rethrow_exception(run.failure);
    csv.write(run.reports.back());
    if (args.has("--render") && i == n / 2) {
      shown_scan = scan;
      shown_features = odometry.lastScanFeatures();
    }
    progress.update(i + 1);
  };
  cfear::runLockstep(sequence, n, {&run}, hooks);
  progress.finish();
  csv.commit();

  // Every pose computed so far, also after Ctrl-C.
  cfear::RunResults results =
      cfear::runResultsOf(input.label, odometry.trajectory(), sequence, config, n);
  results.interrupted = g_interrupted != 0;
  const auto drift = cfear::writeRunResults(stage, results);
  if (!out_bag.empty()) cfear::writeEstimateBag((stage / out_bag).string(), results.estimate);
  keyframe_map.close();
#ifdef CFEAR_WITH_RENDER
  if (args.has("--render")) {
    cfear::render::FigureInputs figures;
    figures.estimate = results.estimate;
    figures.ground_truth = results.ground_truth;
    figures.times = cfear::render::stageTimesOf(run.reports);
    figures.keyframe_map = odometry.keyframeMap();
    if (!shown_scan.intensity.empty()) {
      figures.scan = &shown_scan;
      figures.scan_features = shown_features;
    }
    for (const auto& f : cfear::render::writeFigures(figures, stage))
      std::printf("cfear_odometry: wrote %s\n",
                  (output.destination() / std::filesystem::path(f).filename()).c_str());
    const std::string no_drift = cfear::render::whyNoDriftFigure(figures);
    if (!no_drift.empty()) std::printf("cfear_odometry: no drift.png: %s\n", no_drift.c_str());
  }
#endif
  output.commit();
  cfear::cli::printRunSummary(input.label, config, run, n, progress.elapsed_s(),
                              g_interrupted != 0);
  std::printf("%s\nresults in %s\n", cfear::driftLine(drift, results).c_str(),
              output.destination().string().c_str());
  if (g_interrupted)
    std::printf(
        "interrupted: the results hold the %zu poses computed before the signal "
        "(status.txt says so)\n",
        results.estimate.size());
  return g_interrupted ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_odometry", run, argc, argv); }
