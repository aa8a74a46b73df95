// cfear_eval: the KITTI odometry drift of estimated trajectories against ground truth, per
// sequence and overall, plus ATE and RPE, as the authors' evaluation (radar_kitti_benchmark:
// start every 10th frame, segments pooled) or pyboreas' 2-D protocol (every 4th frame,
// averaged per sequence, then over sequences).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>

#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/evaluation_plan.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/io/atomic_file.h"
#include "cli_args.h"

namespace {

const char* kUsage = R"(usage: cfear_eval --gt <ground truth> --est <estimate> [options]

--gt is one of
  a trajectory file (KITTI, TUM or Boreas benchmark format), or a folder of them;
  a dataset sequence folder in its own layout: Oxford (gt/radar_odometry.csv +
    radar.timestamps), Boreas (applanix/radar_poses.csv + radar/), MulRan (global_pose.csv +
    polar scans); its ground truth is taken per scan;
  a dataset root holding several sequence folders (e.g. a Boreas root of boreas-* folders).
--est is one of
  a trajectory file, or a folder of them (with a dataset: pyboreas predictions, <sequence>.txt
    each, also '<sequence>_<anything>.txt' as pyboreas reads them);
  a results folder of cfear_odometry (against a dataset: its <sequence>.txt, paired with the
    scans by their file stamps, so a run with --max-scans or one that was interrupted pairs
    with exactly the scans it covered; such a run is marked partial);
  a folder of results folders, one per sequence of a dataset root.
Folders of trajectory files are paired by file name (gt/01.txt with est/01.txt; also the
seed authors' gt/<sequence>01.txt with est/<sequence>.txt, and a results folder with the
ground-truth file of its sequence), estimates with a dataset's sequences by sequence name. Formats are recognised from the numbers on a
line (12 KITTI, 13 Boreas benchmark, 8 TUM) unless --format is given; with timestamps on both
sides poses are paired by time, otherwise by line. A results folder against a trajectory
file gives its trajectory in the file's format.

options:
  --protocol NAME   kitti (default: radar_kitti_benchmark, every --step frames, segments
                    pooled) or boreas (pyboreas 2-D: every 4th frame, per-sequence mean)
  --step N          start frame spacing (default 10 for kitti, 4 for boreas)
  --format NAME     kitti, tum or boreas for the trajectory files (a dataset has its own)
  --csv FILE        also write the table as CSV (written atomically)
  --help, -h        this text
  --version         the library version
)";

struct Row {
  std::string name;
  std::size_t poses;
  double length_m;
  cfear::DriftResult drift;
  cfear::TrajectoryErrors errors;
  std::string partial;  // why it covers less than its sequence, or empty
};

Row evaluate(const cfear::EvaluationJob& job, std::optional<cfear::TrajectoryFormat> format,
             int step, bool planar) {
  const cfear::EvaluationPair pair = cfear::loadEvaluationPair(job, format);
  const cfear::PairedTrajectories& p = pair.poses;
  Row row{job.name, p.estimate.size(), cfear::pathLength_m(p.ground_truth), {}, {}, pair.partial};
  // A path shorter than the first segment has no drift; its ATE and RPE are still printed.
  row.drift = cfear::kittiDrift(p.ground_truth, p.estimate, step,
                                {100, 200, 300, 400, 500, 600, 700, 800}, planar);
  row.errors = cfear::trajectoryErrors(p.ground_truth, p.estimate);
  const bool has_drift = !row.drift.segments.empty();  // else the drift is NaN: printed n/a
  for (double v : {has_drift ? row.drift.translation_percent : 0.0,
                   has_drift ? row.drift.rotation_deg_per_100m : 0.0, row.errors.ate_rmse_m,
                   row.errors.rpe_mean_m, row.errors.rpe_mean_deg, row.errors.rpe_std_m,
                   row.errors.rpe_std_deg})
    if (!std::isfinite(v))
      throw cfear::Error(job.estimate, "the evaluation gave a non-finite number; no table printed");
  return row;
}

void writeCsv(const std::string& path, const std::vector<Row>& rows,
              const cfear::DriftSummary& all) {
  cfear::writeTextFileAtomically(path, [&](std::ostream& o) {
    o.precision(10);  // the authors' result.txt prints 5 decimals: 158.41470, not 158.415
    o << "sequence,poses,path_m,segments,translation_percent,rotation_deg_per_100m,ate_m,rpe_m,"
         "rpe_deg,rpe_std_m,rpe_std_deg,partial\n";
    for (const auto& r : rows) {  // an undefined drift is an empty field, never 0
      o << r.name << ',' << r.poses << ',' << r.length_m << ',' << r.drift.segments.size() << ',';
      if (!r.drift.segments.empty())
        o << r.drift.translation_percent << ',' << r.drift.rotation_deg_per_100m;
      else
        o << ',';
      o << ',' << r.errors.ate_rmse_m << ',' << r.errors.rpe_mean_m << ',' << r.errors.rpe_mean_deg
        << ',' << r.errors.rpe_std_m << ',' << r.errors.rpe_std_deg << ',' << r.partial << '\n';
    }
    o << "overall,,," << all.segments << ',';
    if (all.segments > 0)
      o << all.translation_percent << ',' << all.rotation_deg_per_100m;
    else
      o << ',';
    o << ",,,,,,\n";
  });
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage,
                              {"--gt", "--est", "--protocol", "--step", "--format", "--csv"}, {});
  if (args.helpShown()) return 0;
  if (!args.has("--gt") || !args.has("--est") || !args.positional().empty())
    throw cfear::Error("", "expected --gt and --est (see --help)");
  const std::string protocol = args.text("--protocol", "kitti");
  if (protocol != "kitti" && protocol != "boreas")
    throw cfear::Error("", "unknown protocol '" + protocol + "' (expected kitti or boreas)");
  const bool boreas = protocol == "boreas";
  const int step = args.integer("--step", boreas ? 4 : 10);
  if (step < 1) throw cfear::Error("", "--step must be at least 1");
  std::optional<cfear::TrajectoryFormat> format;
  if (args.has("--format")) format = cfear::trajectoryFormatFromName(args.text("--format", ""));

  std::vector<Row> rows;
  std::vector<cfear::DriftResult> drifts;  // of the sequences long enough to have one
  for (const auto& job :
       cfear::planEvaluation(args.text("--gt", ""), args.text("--est", ""), format)) {
    rows.push_back(evaluate(job, format, step, boreas));
    if (!rows.back().drift.segments.empty()) drifts.push_back(rows.back().drift);
  }
  const cfear::DriftSummary all = cfear::overallDrift(
      drifts, boreas ? cfear::DriftPooling::kSequences : cfear::DriftPooling::kSegments);
  const auto drift = [](std::size_t segments, double percent, double deg_per_100m) {
    char text[64] = "n/a | n/a";  // no segment: no drift, never 0
    if (segments > 0) std::snprintf(text, sizeof text, "%.4f | %.4f", percent, deg_per_100m);
    return std::string(text);
  };
  std::printf(
      "| sequence | poses | path m | segments | drift %% | deg/100m | ATE RMSE m | RPE mean m | "
      "RPE mean deg |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  bool undefined = false;
  for (const auto& r : rows) {
    undefined = undefined || r.drift.segments.empty();
    const std::string name = r.partial.empty() ? r.name : r.name + " (partial)";
    std::printf(
        "| %s | %zu | %.1f | %zu | %s | %.3f | %.4f | %.4f |\n", name.c_str(), r.poses, r.length_m,
        r.drift.segments.size(),
        drift(r.drift.segments.size(), r.drift.translation_percent, r.drift.rotation_deg_per_100m)
            .c_str(),
        r.errors.ate_rmse_m, r.errors.rpe_mean_m, r.errors.rpe_mean_deg);
  }
  std::printf("| overall (%s) | | | %zu | %s | | | |\n",
              boreas ? "mean of sequences" : "pooled segments", all.segments,
              drift(all.segments, all.translation_percent, all.rotation_deg_per_100m).c_str());
  if (undefined)
    std::printf(
        "n/a: the ground-truth path is shorter than the first 100 m segment, so there is "
        "no drift; ATE and RPE still apply\n");
  for (const auto& r : rows)
    if (!r.partial.empty()) std::printf("partial: %s: %s\n", r.name.c_str(), r.partial.c_str());
  std::printf(
      "ATE RMSE: position error, both trajectories relative to their first pose, no "
      "other alignment (evo_ape --align_origin); RPE: mean over consecutive frames "
      "(evo_rpe --delta 1 --delta_unit f)\n");
  if (args.has("--csv")) writeCsv(args.text("--csv", ""), rows, all);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_eval", run, argc, argv); }
