// cfear_convert: a radar dataset folder (Oxford, Boreas, MulRan) to one PCD file per scan,
// plus the ground truth as a trajectory file. Output is staged in a hidden folder and moved
// into place only when every scan converted, so a failure leaves no partial output.
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/pcd_io.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"
#include "progress.h"
#include "staged_output.h"

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage = R"(usage: cfear_convert <dataset folder> <output folder> [options]
       cfear_convert --simulate SCENE <output folder> [--length-m M] [--seed N] [options]

Writes <output folder>/<scan name>.pcd for every scan (binary PCD, PointRadar fields
x y z intensity time_offset_s) and, when the dataset has ground truth,
ground_truth.tum (TUM) and ground_truth_kitti.txt (KITTI), one pose per scan.

options:
  --dataset NAME       auto (default), oxford, boreas or mulran
  --simulate SCENE     convert a simulated Oxford drive instead (urban, suburban, highway,
                       forest, corridor), rendered in memory
  --length-m M         length of the simulated drive (default 200)
  --seed N             seed of the simulated drive (default 7)
  --dense              save the whole polar scan as an organized cloud (azimuths x bins)
  --ascii              ASCII PCD instead of binary
  --k N                bins kept per azimuth (default 12)
  --z-min Z            minimum intensity, 0..255 (default 60)
  --min-distance M     ignore bins closer than M metres (default 2.5)
  --resolution M       override the dataset's range resolution (m/bin)
  --limit N            convert only the first N scans
  --no-gt              do not read or write ground truth
  --force              write into an output folder that already has files
  --quiet              no progress output
  --help               this text
)";

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv,
                              {"--dataset", "--k", "--z-min", "--min-distance", "--resolution",
                               "--limit", "--simulate", "--length-m", "--seed"},
                              {"--dense", "--ascii", "--no-gt", "--force", "--quiet", "--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  const bool simulated = args.has("--simulate");
  const auto& pos = args.positional();
  if (pos.size() != (simulated ? 1u : 2u))
    throw cfear::Error("", simulated
                               ? "--simulate takes exactly one output folder (see --help)"
                               : "expected a dataset folder and an output folder (see --help)");
  cfear::KStrongestParams filter_params;
  filter_params.k = args.integer("--k", 12);
  filter_params.z_min = args.number("--z-min", 60.0);
  filter_params.min_distance_m = args.number("--min-distance", 2.5);
  if (filter_params.k < 1) throw cfear::Error("", "--k must be at least 1");
  if (filter_params.z_min < 0 || filter_params.z_min > 255)
    throw cfear::Error("", "--z-min must be within 0..255");
  if (filter_params.min_distance_m < 0)
    throw cfear::Error("", "--min-distance must not be negative");
  cfear::SequenceOptions options;
  options.load_ground_truth = !args.has("--no-gt");
  options.range_resolution_m = args.number("--resolution", 0.0);
  if (args.has("--resolution") && options.range_resolution_m <= 0)
    throw cfear::Error("", "--resolution must be positive");
  const bool quiet = args.has("--quiet");

  cfear::cli::StagedOutput output(pos.back(), args.has("--force"));

  std::unique_ptr<cfear::ScanSequence> sequence;
  if (simulated) {
    cfear::sim::SimulationParams sim;
    sim.scene = cfear::sim::sceneFromName(args.text("--simulate", "urban"));
    sim.length_m = args.number("--length-m", 200.0);
    sim.seed = static_cast<std::uint32_t>(std::max(0, args.integer("--seed", 7)));
    sequence = std::make_unique<cfear::sim::SimulatedSequence>(sim);
  } else {
    sequence = cfear::openScanSequence(
        pos[0], cfear::datasetKindFromName(args.text("--dataset", "auto")), options);
  }
  const int limit = args.integer("--limit", 0);
  if (args.has("--limit") && limit < 1) throw cfear::Error("", "--limit must be at least 1");
  const std::size_t num_scans =
      limit > 0 ? std::min<std::size_t>(limit, sequence->size()) : sequence->size();

  const fs::path stage = output.begin();

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setParams(filter_params);
  const auto encoding =
      args.has("--ascii") ? cfear::PcdEncoding::kAscii : cfear::PcdEncoding::kBinary;
  pcl::PointCloud<cfear::PointRadar> cloud;
  cfear::cli::Progress progress(num_scans, "converting", quiet);
  std::size_t total_points = 0;
  for (std::size_t i = 0; i < num_scans; ++i) {
    if (g_interrupted) throw cfear::Error("", "interrupted; no output written");
    const cfear::PolarScan scan = sequence->read(i);
    if (args.has("--dense"))
      cfear::polarScanToCloud(scan, cloud);
    else
      filter.filterScan(scan, cloud);
    total_points += cloud.size();
    cfear::savePcdAtomically((stage / (scan.name + ".pcd")).string(), cloud, encoding);
    progress.update(i + 1);
  }
  progress.finish();
  std::string gt_note = "no ground truth";
  if (sequence->groundTruth()) {
    const cfear::Trajectory gt(sequence->groundTruth()->begin(),
                               sequence->groundTruth()->begin() + num_scans);
    cfear::writeTrajectory((stage / "ground_truth.tum").string(), gt,
                           cfear::TrajectoryFormat::kTum);
    cfear::writeTrajectory((stage / "ground_truth_kitti.txt").string(), gt,
                           cfear::TrajectoryFormat::kKitti);
    gt_note = std::string("ground truth from ") +
              (simulated ? "the simulator" : sequence->groundTruthPath()) + " -> ground_truth.tum";
  }
  output.commit();
  std::printf("cfear_convert: %zu %s scans -> %s (%s, mean %.0f points/scan) in %.1f s; %s\n",
              num_scans, cfear::datasetKindName(sequence->kind()).c_str(),
              output.destination().string().c_str(), args.has("--dense") ? "dense" : "k-strongest",
              static_cast<double>(total_points) / num_scans, progress.elapsed_s(), gt_note.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_convert", run, argc, argv); }
