// cfear_render: the figures of a cfear_odometry results folder, rendered offscreen with VTK
// (no display needed: a private Xvfb is started when there is none): the trajectory over
// the ground truth, drift against segment length, time per scan by stage, and the keyframe
// map; with --scan, one scan of a dataset with its filtered and surface points.
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cli_args.h"
#include "figures.h"
#include "text_table.h"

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

cfear::render::StageTimes readTimes(const fs::path& csv) {
  const auto rows = cfear::cli::readCsv(csv.string());
  cfear::render::StageTimes t;
  for (const auto& r : rows.rows) {
    t.filter_ms.push_back(rows.number(r, "filter_ms"));
    t.compensation_ms.push_back(rows.number(r, "compensation_ms"));
    t.features_ms.push_back(rows.number(r, "features_ms"));
    t.registration_ms.push_back(rows.number(r, "registration_ms"));
  }
  return t;
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, {"--out", "--scan", "--index"}, {"--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (args.positional().size() != 1)
    throw cfear::Error("", "expected one results folder (see --help)");
  const fs::path results(args.positional()[0]);
  const fs::path trajectory = results / "trajectory_kitti.txt";
  if (!fs::exists(trajectory))
    throw cfear::Error(trajectory.string(), "not found (is this a cfear_odometry results folder?)");
  cfear::cli::FigureInputs in;
  in.estimate = cfear::readTrajectory(trajectory.string(), cfear::TrajectoryFormat::kKitti);
  if (fs::exists(results / "ground_truth_kitti.txt")) {
    in.ground_truth = cfear::readTrajectory((results / "ground_truth_kitti.txt").string(),
                                            cfear::TrajectoryFormat::kKitti);
    if (in.ground_truth->size() != in.estimate.size())
      throw cfear::Error((results / "ground_truth_kitti.txt").string(),
                         "has " + std::to_string(in.ground_truth->size()) +
                             " poses, the trajectory " + std::to_string(in.estimate.size()));
  }
  if (fs::exists(results / "scans.csv")) in.times = readTimes(results / "scans.csv");
  if (fs::exists(results / "keyframe_map.pcd")) {
    pcl::PointCloud<cfear::PointSurface> map;
    if (pcl::io::loadPCDFile((results / "keyframe_map.pcd").string(), map) != 0)
      throw cfear::Error((results / "keyframe_map.pcd").string(), "cannot read PCD file");
    for (const auto& p : map) in.keyframe_map.push_back(cfear::fromPointSurface(p));
  }
  cfear::PolarScan scan;
  if (args.has("--scan")) {
    const auto seq = cfear::openScanSequence(args.text("--scan", ""));
    const int index = args.integer("--index", 0);
    if (index < 0 || static_cast<std::size_t>(index) >= seq->size())
      throw cfear::Error(
          args.text("--scan", ""),
          "--index " + std::to_string(index) + " is outside 0.." + std::to_string(seq->size() - 1));
    scan = seq->read(index);
    pcl::PointCloud<cfear::PointRadar>::Ptr points(new pcl::PointCloud<cfear::PointRadar>);
    cfear::RadarKStrongestFilter<cfear::PointRadar>().filterScan(scan, *points);
    cfear::GridNormalEstimation<cfear::PointRadar> est;
    est.setInputCloud(points);
    pcl::PointCloud<cfear::PointSurface> features;
    est.compute(features);
    for (const auto& p : features) in.scan_features.push_back(cfear::fromPointSurface(p));
    in.scan = &scan;
  }
  const fs::path out(args.text("--out", results.string()));
  fs::create_directories(out);
  for (const auto& f : cfear::cli::writeFigures(in, out))
    std::printf("cfear_render: wrote %s\n", f.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_render", run, argc, argv); }
