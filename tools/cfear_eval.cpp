// cfear_eval: the KITTI odometry drift of estimated trajectories against ground truth, per
// sequence and overall, plus ATE and RPE, as the authors' evaluation (radar_kitti_benchmark:
// start every 10th frame, segments pooled) or pyboreas' 2-D protocol (every 4th frame,
// averaged per sequence, then over sequences).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cli_args.h"

namespace fs = std::filesystem;

namespace {

const char* kUsage = R"(usage: cfear_eval --gt <file or folder> --est <file or folder> [options]

Folders are paired by file name (e.g. gt/01.txt with est/01.txt). Formats are recognised from
the numbers on a line (12 KITTI, 13 Boreas benchmark, 8 TUM) unless --format is given; with
timestamps on both sides poses are paired by time, otherwise by line.

options:
  --protocol NAME   kitti (default: radar_kitti_benchmark, every --step frames, segments
                    pooled) or boreas (pyboreas 2-D: every 4th frame, per-sequence mean)
  --step N          start frame spacing (default 10 for kitti, 4 for boreas)
  --format NAME     kitti, tum or boreas for both files (default: recognise)
  --csv FILE        also write the table as CSV (written atomically)
  --help            this text
)";

cfear::TrajectoryFormat detectFormat(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw cfear::Error(path, "cannot open trajectory file");
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream tokens(line);
    int n = 0;
    for (std::string t; tokens >> t;) ++n;
    if (n == 12) return cfear::TrajectoryFormat::kKitti;
    if (n == 13) return cfear::TrajectoryFormat::kBoreas;
    if (n == 8) return cfear::TrajectoryFormat::kTum;
    throw cfear::Error(path, "not a trajectory: " + std::to_string(n) +
                                 " numbers on a line (KITTI 12, Boreas 13, TUM 8)");
  }
  throw cfear::Error(path, "empty trajectory file");
}

// Pairs estimate poses with ground-truth poses by timestamp (nearest within a tenth of the median
// frame interval) when both have timestamps, by index otherwise.
void pairUp(cfear::Trajectory& gt, cfear::Trajectory& est, bool timed, const std::string& gt_path,
            const std::string& est_path) {
  if (!timed) {
    if (gt.size() != est.size())
      throw cfear::Error(est_path, std::to_string(est.size()) + " poses but the ground truth " +
                                       gt_path + " has " + std::to_string(gt.size()) +
                                       " (and no timestamps to pair them)");
    return;
  }
  std::vector<std::int64_t> gaps;
  for (std::size_t i = 1; i < gt.size(); ++i)
    gaps.push_back(gt[i].timestamp_us - gt[i - 1].timestamp_us);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const std::int64_t tolerance = gaps.empty() ? 0 : gaps[gaps.size() / 2] / 10;
  cfear::Trajectory paired_gt;
  for (const auto& e : est) {
    const auto it = std::lower_bound(
        gt.begin(), gt.end(), e.timestamp_us,
        [](const cfear::StampedPose& p, std::int64_t t) { return p.timestamp_us < t; });
    const cfear::StampedPose* best = nullptr;
    for (auto c : {it, it == gt.begin() ? it : it - 1})
      if (c != gt.end() && (!best || std::llabs(c->timestamp_us - e.timestamp_us) <
                                         std::llabs(best->timestamp_us - e.timestamp_us)))
        best = &*c;
    if (!best || std::llabs(best->timestamp_us - e.timestamp_us) > tolerance)
      throw cfear::Error(est_path, "pose at " + std::to_string(e.timestamp_us) +
                                       " us has no ground-truth pose within " +
                                       std::to_string(tolerance) + " us in " + gt_path);
    paired_gt.push_back(*best);
  }
  gt = std::move(paired_gt);
}

struct Row {
  std::string name;
  std::size_t poses;
  double length_m;
  cfear::DriftResult drift;
  cfear::TrajectoryErrors errors;
};

int run(int argc, char** argv) {
  const cfear::cli::Args args(
      argc, argv, {"--gt", "--est", "--protocol", "--step", "--format", "--csv"}, {"--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.has("--gt") || !args.has("--est") || !args.positional().empty())
    throw cfear::Error("", "expected --gt and --est (see --help)");
  const std::string protocol = args.text("--protocol", "kitti");
  if (protocol != "kitti" && protocol != "boreas")
    throw cfear::Error("", "unknown protocol '" + protocol + "' (expected kitti or boreas)");
  const bool boreas = protocol == "boreas";
  const int step = args.integer("--step", boreas ? 4 : 10);
  if (step < 1) throw cfear::Error("", "--step must be at least 1");
  const fs::path gt_root(args.text("--gt", "")), est_root(args.text("--est", ""));
  std::vector<std::pair<fs::path, fs::path>> pairs;
  std::error_code ec;
  if (fs::is_directory(est_root, ec)) {
    if (!fs::is_directory(gt_root, ec))
      throw cfear::Error(gt_root.string(), "--est is a folder, so --gt must be one too");
    std::map<std::string, fs::path> gts;
    for (const auto& f : fs::directory_iterator(gt_root))
      if (f.is_regular_file()) gts[f.path().filename().string()] = f.path();
    for (const auto& f : fs::directory_iterator(est_root)) {
      if (!f.is_regular_file()) continue;
      const auto it = gts.find(f.path().filename().string());
      if (it != gts.end()) pairs.push_back({it->second, f.path()});
    }
    std::sort(pairs.begin(), pairs.end());
    if (pairs.empty())
      throw cfear::Error(est_root.string(),
                         "no file with the same name as one in " + gt_root.string());
  } else {
    if (!fs::exists(est_root, ec))
      throw cfear::Error(est_root.string(), "trajectory file not found");
    if (!fs::exists(gt_root, ec))
      throw cfear::Error(gt_root.string(), "ground-truth file not found");
    pairs.push_back({gt_root, est_root});
  }

  std::vector<Row> rows;
  std::vector<cfear::DriftSegment> pooled;
  for (const auto& [gt_path, est_path] : pairs) {
    const auto gt_format = args.has("--format")
                               ? cfear::trajectoryFormatFromName(args.text("--format", ""))
                               : detectFormat(gt_path.string());
    const auto est_format = args.has("--format")
                                ? cfear::trajectoryFormatFromName(args.text("--format", ""))
                                : detectFormat(est_path.string());
    cfear::Trajectory gt = cfear::readTrajectory(gt_path.string(), gt_format);
    cfear::Trajectory est = cfear::readTrajectory(est_path.string(), est_format);
    pairUp(gt, est,
           gt_format != cfear::TrajectoryFormat::kKitti &&
               est_format != cfear::TrajectoryFormat::kKitti,
           gt_path.string(), est_path.string());
    Row row{est_path.stem().string(), est.size(), cfear::pathLength_m(gt), {}, {}};
    row.drift = cfear::kittiDrift(gt, est, step, {100, 200, 300, 400, 500, 600, 700, 800}, boreas);
    if (row.drift.segments.empty()) {
      char msg[160];
      std::snprintf(
          msg, sizeof msg,
          "no drift segment: the ground-truth path is %.1f m, shorter than the first 100 m segment",
          row.length_m);
      throw cfear::Error(gt_path.string(), msg);
    }
    row.errors = cfear::trajectoryErrors(gt, est);
    pooled.insert(pooled.end(), row.drift.segments.begin(), row.drift.segments.end());
    rows.push_back(row);
  }
  // Overall: pooled segments (radar_kitti_benchmark) or the mean of sequences (pyboreas).
  double t_all = 0, r_all = 0;
  if (boreas) {
    for (const auto& r : rows)
      t_all += r.drift.translation_percent / rows.size(),
          r_all += r.drift.rotation_deg_per_100m / rows.size();
  } else {
    for (const auto& s : pooled) t_all += s.translation_error, r_all += s.rotation_error;
    t_all *= 100.0 / pooled.size();
    r_all *= 100.0 * 180.0 / M_PI / pooled.size();
  }
  std::printf(
      "| sequence | poses | path m | segments | drift %% | deg/100m | ATE m | RPE m | RPE deg |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& r : rows)
    std::printf("| %s | %zu | %.1f | %zu | %.4f | %.4f | %.3f | %.4f | %.4f |\n", r.name.c_str(),
                r.poses, r.length_m, r.drift.segments.size(), r.drift.translation_percent,
                r.drift.rotation_deg_per_100m, r.errors.ate_rmse_m, r.errors.rpe_mean_m,
                r.errors.rpe_mean_deg);
  std::printf("| overall (%s) | | | %zu | %.4f | %.4f | | | |\n",
              boreas ? "mean of sequences" : "pooled segments", pooled.size(), t_all, r_all);
  if (args.has("--csv")) {
    cfear::writeTextFileAtomically(args.text("--csv", ""), [&](std::ostream& o) {
      o << "sequence,poses,path_m,segments,translation_percent,rotation_deg_per_100m,ate_m,rpe_m,"
           "rpe_deg\n";
      for (const auto& r : rows)
        o << r.name << ',' << r.poses << ',' << r.length_m << ',' << r.drift.segments.size() << ','
          << r.drift.translation_percent << ',' << r.drift.rotation_deg_per_100m << ','
          << r.errors.ate_rmse_m << ',' << r.errors.rpe_mean_m << ',' << r.errors.rpe_mean_deg
          << '\n';
      o << "overall,,," << pooled.size() << ',' << t_all << ',' << r_all << ",,,\n";
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_eval", run, argc, argv); }
