// cfear_compare: CFEAR against the registrations a PCL user would try instead (ICP, GICP,
// NDT, NDT-2D), in one odometry pipeline with only the registration swapped, on the same
// scans: accuracy against ground truth, median time per scan, failures. Each PCL method gets
// a small parameter sweep first (on the input's first scans) and keeps its best setting.
#include <pcl/console/print.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cfear/baselines/pcl_baseline_matcher.h"
#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/staged_folder.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/run/input_spec.h"
#include "cli_args.h"
#include "comparison.h"
#include "progress.h"
#ifdef CFEAR_WITH_RENDER
#include "cfear/io/run_files.h"
#include "cfear/render/plots.h"
#include "cfear/render/x_display.h"
#endif

namespace fs = std::filesystem;

namespace {

const char* kUsage = R"(usage: cfear_compare INPUT [INPUT ...] --out FOLDER [options]

INPUT is one of
  FOLDER              a dataset folder with ground truth (Oxford, Boreas, MulRan)
  sim:SCENE[:M]       a simulated drive: urban, suburban, highway (the stress test), forest,
                      corridor, motorway (a realistic one), of M metres (default 2000)
  sim-along:FILE[@NAME]
                      a simulated drive along a real route, scan k at the route's pose k: an
                      Oxford radar_odometry.csv, a Boreas applanix/radar_poses.csv, KITTI poses
                      (12 numbers a line, one pose per 4 Hz radar frame, e.g. the seed paper's
                      job_N/gt/01.txt) or a Boreas benchmark file (a timestamp and 12 numbers),
                      filed as sim_along_NAME (without @NAME: the file stem; <D>/job_N/gt/01.txt
                      gives <D>_job_N, <seq>/applanix/radar_poses.csv gives <seq>)

options:
  --out FOLDER        where the tables, trajectories and plots go (required)
  --methods LIST      comma-separated; default every CFEAR preset and pcl-icp, pcl-gicp,
                      pcl-ndt, pcl-ndt2d
  --tune-scans N      the PCL sweep runs on the first N scans of each input (default 400);
                      an input no longer than N is swept whole and not run again
  --no-sweep          PCL methods keep the first setting of their sweep
  --max-scans N       use only the first N scans of each input
  --seed N            simulation seed (default 7)
  --no-plot           skip the VTK figure (accuracy against time per scan)
  --force             overwrite a non-empty results folder
  --quiet             no progress output
  --help, -h          this text
  --version           the library version

Every method shares the pipeline of cfear-ctf-s10 for the dataset (k-strongest filter,
motion compensation, keyframe rule, constant-velocity guess, plausibility check, 10
keyframes); CFEAR presets use their own published settings. Times are the median wall time
of one scan through the whole pipeline (decoding excluded), single thread.

Writes comparison.md (every table), and per input a folder with results.csv, sweep.csv,
the trajectory of each method (KITTI format), ground_truth_kitti.txt and
accuracy_vs_time.png.
)";

std::string machineText() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  int cores = 0;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0 && cores++ == 0) model = line.substr(line.find(':') + 2);
  utsname u{};
  uname(&u);
  return model + ", " + std::to_string(cores) + " cores, " + u.sysname + " " + u.release;
}

// Every method the user names, split into CFEAR's presets and PCL's methods.
void splitMethods(const std::string& list, std::vector<std::string>& presets,
                  std::vector<std::string>& pcl_methods) {
  std::vector<std::string> methods;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');)
    if (!item.empty()) methods.push_back(item);
  if (methods.empty()) throw cfear::Error("", "--methods names no method");
  const std::vector<std::string> known = cfear::presetNames();
  for (const auto& m : methods) {
    if (cfear::pclMethodFromName(m))
      pcl_methods.push_back(m);
    else if (std::find(known.begin(), known.end(), m) != known.end())
      presets.push_back(m);
    else
      throw cfear::Error("", "--methods: unknown method '" + m + "'");
  }
}

void plot(const cfear::InputComparison& c, const std::string& label, const fs::path& folder) {
#ifdef CFEAR_WITH_RENDER
  cfear::render::EnsureXDisplay display;
  std::vector<cfear::render::MethodPoint> points;
  for (const auto& r : c.rows)
    points.push_back({r.method, r.median_ms, r.accuracy.translation, r.ours});
  cfear::render::renderAccuracyVsTime(
      points, c.drift() ? "translation drift (%)" : "mean error per scan pair (m)",
      label + ": accuracy against time per scan", (folder / "accuracy_vs_time.png").string());
#else
  (void)c, (void)folder;
  std::fprintf(stderr, "cfear_compare: %s: no plot, this build has no VTK rendering\n",
               label.c_str());
#endif
}

// One input: its results folder and its section of comparison.md.
std::string compareInput(const cfear::OpenedInput& in, std::size_t n,
                         const std::vector<std::string>& presets,
                         const std::vector<std::string>& pcl_methods,
                         cfear::ComparisonSettings settings, bool draw, bool quiet,
                         const fs::path& folder) {
  std::unique_ptr<cfear::cli::Progress> progress;
  std::string shown;
  settings.progress = [&](const std::string& stage, std::size_t done, std::size_t total) {
    if (stage != shown) {
      if (progress) progress->finish();
      progress = std::make_unique<cfear::cli::Progress>(
          total, in.label + (stage == "sweep" ? " (sweep)" : ""), quiet);
      shown = stage;
    }
    progress->update(done);
  };
  const cfear::InputComparison c =
      cfear::compareOnInput(*in.sequence, n, presets, pcl_methods, settings);
  if (progress) progress->finish();
  fs::create_directories(folder);
  for (const auto& [method, trajectory] : c.trajectories)
    cfear::writeTrajectory((folder / (method + "_kitti.txt")).string(), trajectory,
                           cfear::TrajectoryFormat::kKitti);
  const cfear::Trajectory& gt = *in.sequence->groundTruth();
  const cfear::Trajectory gt_used(gt.begin(), gt.begin() + static_cast<std::ptrdiff_t>(n));
  cfear::writeTrajectory((folder / cfear::run_files::kGroundTruthKitti).string(), gt_used,
                         cfear::TrajectoryFormat::kKitti);
  cfear::writeComparisonCsv((folder / "results.csv").string(), c.rows, c.reference_ms);
  cfear::writeComparisonCsv((folder / "sweep.csv").string(), c.sweep_rows, 0);
  if (draw) plot(c, in.label, folder);

  std::ostringstream md;
  char heading[256];
  std::snprintf(heading, sizeof heading, "\n## %s: %s, %zu scans, %.0f m\n\n", in.label.c_str(),
                in.description.c_str(), n, cfear::pathLength_m(gt_used));
  md << heading
     << (c.drift() ? "KITTI drift (100-800 m segments).\n\n"
                   : "Mean relative pose error per consecutive scan pair.\n\n")
     << cfear::comparisonTable(c.rows, c.drift(), c.reference_ms);
  if (!c.sweep_rows.empty())
    md << "\nSweep"
       << (c.swept_whole ? " (the whole input)"
                         : " (first " + std::to_string(c.tune_scans) + " scans)")
       << ", each PCL method keeps its best translation error:\n\n"
       << cfear::comparisonTable(c.sweep_rows, c.sweep_rows.front().accuracy.drift, 0);
  return md.str();
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage,
                              {"--out", "--methods", "--tune-scans", "--max-scans", "--seed"},
                              {"--no-sweep", "--no-plot", "--force", "--quiet"});
  if (args.helpShown()) return 0;
  if (args.positional().empty()) throw cfear::Error("", "expected at least one input (see --help)");
  if (!args.has("--out")) throw cfear::Error("", "--out FOLDER is required");
  cfear::ComparisonSettings settings;
  const int tune_scans = args.integer("--tune-scans", 400);
  if (tune_scans < 2) throw cfear::Error("", "--tune-scans must be at least 2");
  settings.tune_scans = static_cast<std::size_t>(tune_scans);
  settings.sweep = !args.has("--no-sweep");
  const int max_scans = args.integer("--max-scans", 0);
  if (args.has("--max-scans") && max_scans < 2)
    throw cfear::Error("", "--max-scans must be at least 2");
  const auto seed = args.seed();
  std::vector<std::string> presets, pcl_methods;
  std::string every;  // CFEAR's presets, then PCL's methods
  for (const auto& name : cfear::presetNames()) every += name + ",";
  splitMethods(args.text("--methods", every + "pcl-icp,pcl-gicp,pcl-ndt,pcl-ndt2d"), presets,
               pcl_methods);

  // Open every input before any work, so a bad one fails at once.
  std::vector<cfear::OpenedInput> inputs;
  for (const auto& spec : args.positional()) {
    inputs.push_back(cfear::openInput(cfear::parseInputSpec(spec, seed)));
    if (!inputs.back().sequence->groundTruth())
      throw cfear::Error(spec, "no ground truth: cannot measure accuracy");
    if (inputs.back().sequence->size() < 2) throw cfear::Error(spec, "fewer than two scans");
  }
  cfear::StagedFolder output(args.text("--out", ""), args.has("--force"));
  cfear::cli::noteLeftovers(output);
  const fs::path out = output.begin();
  // PCL prints an error line for every NDT-2D call without overlap; those are counted as
  // fallbacks instead. (PCL 1.13's ICP, GICP and NDT templates are single-threaded.)
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  std::ostringstream md;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  md << "# cfear_compare\n\nMachine: " << machineText() << "; single thread; " << date
     << ".\n\nCommand: `cfear_compare";
  for (int i = 1; i < argc; ++i) md << ' ' << argv[i];
  md << "`\n";
  for (const cfear::OpenedInput& in : inputs) {
    const std::size_t n =
        max_scans > 0 ? std::min<std::size_t>(max_scans, in.sequence->size()) : in.sequence->size();
    md << compareInput(in, n, presets, pcl_methods, settings, !args.has("--no-plot"),
                       args.has("--quiet"), out / in.label);
  }
  cfear::writeTextFileAtomically((out / "comparison.md").string(),
                                 [&](std::ostream& o) { o << md.str(); });
  output.commit();
  std::cout << md.str() << "\ncfear_compare: results in " << output.destination().string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_compare", run, argc, argv); }
