// cfear_convert: a radar dataset folder (Oxford, Boreas, MulRan) to one PCD file per scan,
// plus the ground truth as a trajectory file. Output is staged in a hidden folder and moved
// into place only when every scan converted, so a failure leaves no partial output.
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cfear/error.h"
#include "cfear/pcl/pcd_io.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/scan_sequence.h"
#include "cfear/synthetic_sequence.h"
#include "cfear/trajectory_io.h"
#include "cli_args.h"
#include "progress.h"

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage = R"(usage: cfear_convert <dataset folder> <output folder> [options]
       cfear_convert --synthetic <output folder> [options]

Writes <output folder>/<scan name>.pcd for every scan (binary PCD, PointRadar fields
x y z intensity time_offset_s) and, when the dataset has ground truth,
ground_truth.tum (TUM) and ground_truth_kitti.txt (KITTI), one pose per scan.

options:
  --dataset NAME       auto (default), oxford, boreas or mulran
  --synthetic          convert a small generated Oxford-format sequence (the demo)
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

struct Staging {
  fs::path final_dir, stage_dir;
  bool final_existed = false;
  bool done = false;
  ~Staging() {
    std::error_code ec;
    if (!done && !stage_dir.empty()) fs::remove_all(stage_dir, ec);
  }
  void commit() {
    if (!final_existed) {
      fs::rename(stage_dir, final_dir);
    } else {
      for (const auto& item : fs::directory_iterator(stage_dir))
        fs::rename(item.path(), final_dir / item.path().filename());
      fs::remove(stage_dir);
    }
    done = true;
  }
};

int run(int argc, char** argv) {
  const cfear::cli::Args args(
      argc, argv, {"--dataset", "--k", "--z-min", "--min-distance", "--resolution", "--limit"},
      {"--synthetic", "--dense", "--ascii", "--no-gt", "--force", "--quiet", "--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  const bool synthetic = args.has("--synthetic");
  const auto& pos = args.positional();
  if (pos.size() != (synthetic ? 1u : 2u))
    throw cfear::Error("", synthetic ? "--synthetic takes exactly one output folder (see --help)"
                                     : "expected a dataset folder and an output folder (see --help)");
  cfear::KStrongestParams filter_params;
  filter_params.k = args.integer("--k", 12);
  filter_params.z_min = args.number("--z-min", 60.0);
  filter_params.min_distance_m = args.number("--min-distance", 2.5);
  if (filter_params.k < 1) throw cfear::Error("", "--k must be at least 1");
  if (filter_params.z_min < 0 || filter_params.z_min > 255)
    throw cfear::Error("", "--z-min must be within 0..255");
  if (filter_params.min_distance_m < 0) throw cfear::Error("", "--min-distance must not be negative");
  cfear::SequenceOptions options;
  options.load_ground_truth = !args.has("--no-gt");
  options.range_resolution_m = args.number("--resolution", 0.0);
  if (args.has("--resolution") && options.range_resolution_m <= 0)
    throw cfear::Error("", "--resolution must be positive");
  const bool quiet = args.has("--quiet");

  Staging staging;
  staging.final_dir = fs::path(pos.back());
  std::error_code ec;
  staging.final_existed = fs::exists(staging.final_dir, ec);
  if (staging.final_existed) {
    if (!fs::is_directory(staging.final_dir, ec))
      throw cfear::Error(staging.final_dir.string(), "output exists and is not a folder");
    if (!fs::is_empty(staging.final_dir, ec) && !args.has("--force"))
      throw cfear::Error(staging.final_dir.string(),
                         "output folder is not empty (use --force to overwrite)");
  }

  std::string input = synthetic ? "" : pos[0];
  fs::path synthetic_dir;
  if (synthetic) {
    synthetic_dir = fs::temp_directory_path() / ("cfear_synthetic." + std::to_string(::getpid()));
    cfear::writeSyntheticOxfordSequence(synthetic_dir.string(), {});
    input = synthetic_dir.string();
  }
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() {
      std::error_code e;
      if (!dir.empty()) fs::remove_all(dir, e);
    }
  } synthetic_cleanup{synthetic_dir};

  const auto kind = cfear::datasetKindFromName(args.text("--dataset", "auto"));
  const auto sequence = cfear::openScanSequence(input, kind, options);
  const int limit = args.integer("--limit", 0);
  if (args.has("--limit") && limit < 1) throw cfear::Error("", "--limit must be at least 1");
  const std::size_t num_scans =
      limit > 0 ? std::min<std::size_t>(limit, sequence->size()) : sequence->size();

  staging.stage_dir = staging.final_existed
                          ? staging.final_dir / (".cfear_convert.partial." + std::to_string(::getpid()))
                          : fs::path(staging.final_dir.string() + ".partial." + std::to_string(::getpid()));
  fs::create_directories(staging.stage_dir, ec);
  if (ec) throw cfear::Error(staging.stage_dir.string(), "cannot create folder (" + ec.message() + ")");

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setParams(filter_params);
  const auto encoding = args.has("--ascii") ? cfear::PcdEncoding::kAscii : cfear::PcdEncoding::kBinary;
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
    cfear::savePcdAtomically((staging.stage_dir / (scan.name + ".pcd")).string(), cloud, encoding);
    progress.update(i + 1);
  }
  progress.finish();
  std::string gt_note = "no ground truth";
  if (sequence->groundTruth()) {
    const cfear::Trajectory gt(sequence->groundTruth()->begin(),
                               sequence->groundTruth()->begin() + num_scans);
    cfear::writeTrajectory((staging.stage_dir / "ground_truth.tum").string(), gt,
                           cfear::TrajectoryFormat::kTum);
    cfear::writeTrajectory((staging.stage_dir / "ground_truth_kitti.txt").string(), gt,
                           cfear::TrajectoryFormat::kKitti);
    gt_note = std::string("ground truth from ") +
              (synthetic ? "the generator" : sequence->groundTruthPath()) + " -> ground_truth.tum";
  }
  staging.commit();
  std::printf("cfear_convert: %zu %s scans -> %s (%s, mean %.0f points/scan) in %.1f s; %s\n",
              num_scans, cfear::datasetKindName(sequence->kind()).c_str(),
              staging.final_dir.string().c_str(), args.has("--dense") ? "dense" : "k-strongest",
              static_cast<double>(total_points) / num_scans, progress.elapsed_s(),
              gt_note.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cfear_convert: error: %s\n", e.what());
    return 1;
  }
}
