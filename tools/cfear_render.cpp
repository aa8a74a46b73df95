// cfear_render: the figures of a cfear_odometry results folder, rendered offscreen with VTK
// (no display needed: a private Xvfb is started when there is none): the trajectory over
// the ground truth, drift against segment length, time per scan by stage, and the keyframe
// map; with --scan, one scan of a dataset with its filtered and surface points.
#include <cstdio>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/eval/evaluation_input.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/io/run_files.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/pcd_io.h"
#include "cfear/render/figures.h"
#include "cli_args.h"

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    R"(usage: cfear_render <results folder> [--out FOLDER] [--scan DATASET --index N]

Reads trajectory_kitti.txt, and if present ground_truth_kitti.txt, scans.csv and
keyframe_map.pcd, from a cfear_odometry results folder and writes trajectory.png,
drift.png, timing.png and keyframe_map.png (into --out, default the results folder).
--scan draws scan N of a dataset folder in Cartesian coordinates with its k-strongest
points (red) and surface points with normals (green).
)";

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage, {"--out", "--scan", "--index"}, {});
  if (args.helpShown()) return 0;
  if (args.positional().size() != 1)
    throw cfear::Error("", "expected one results folder (see --help)");
  const fs::path results(args.positional()[0]);
  const fs::path trajectory = results / cfear::run_files::kTrajectoryKitti;
  if (!fs::exists(trajectory))
    throw cfear::Error(trajectory.string(), "not found (is this a cfear_odometry results folder?)");
  cfear::render::FigureInputs in;
  in.estimate = cfear::readTrajectory(trajectory.string(), cfear::TrajectoryFormat::kKitti);
  cfear::checkEvaluatedPoses(in.estimate, trajectory.string());  // before any output
  const fs::path gt = results / cfear::run_files::kGroundTruthKitti;
  if (fs::exists(gt)) {
    in.ground_truth = cfear::readTrajectory(gt.string(), cfear::TrajectoryFormat::kKitti);
    cfear::checkEvaluatedPoses(*in.ground_truth, gt.string());
    if (in.ground_truth->size() != in.estimate.size())
      throw cfear::Error(gt.string(), "has " + std::to_string(in.ground_truth->size()) +
                                          " poses, the trajectory " +
                                          std::to_string(in.estimate.size()));
  }
  if (fs::exists(results / "scans.csv"))
    in.times =
        cfear::render::stageTimesOf(cfear::readScanReports((results / "scans.csv").string()));
  if (fs::exists(results / "keyframe_map.pcd"))
    in.keyframe_map = cfear::loadSurfacePcd((results / "keyframe_map.pcd").string());
  cfear::PolarScan scan;
  if (args.has("--index") && !args.has("--scan"))
    throw cfear::Error("", "--index picks a scan of --scan's dataset; give --scan too");
  if (args.has("--scan")) {
    const auto sequence = cfear::openScanSequence(args.text("--scan", ""));
    const int index = args.integer("--index", 0);
    if (index < 0 || static_cast<std::size_t>(index) >= sequence->size())
      throw cfear::Error(args.text("--scan", ""), "--index " + std::to_string(index) +
                                                      " is outside 0.." +
                                                      std::to_string(sequence->size() - 1));
    scan = sequence->read(index);
    cfear::RadarPoints points;
    cfear::kStrongestPoints(scan, {}, points);
    in.scan_features = cfear::gridSurfaceFeatures(points, {});
    in.scan = &scan;
  }
  const fs::path out(args.text("--out", results.string()));
  fs::create_directories(out);
  for (const auto& f : cfear::render::writeFigures(in, out))
    std::printf("cfear_render: wrote %s\n", f.c_str());
  const std::string no_drift = cfear::render::whyNoDriftFigure(in);
  if (!no_drift.empty())
    std::printf("cfear_render: no drift.png: %s%s\n", no_drift.c_str(),
                in.ground_truth ? "" : (" (no " + gt.string() + ")").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_render", run, argc, argv); }
