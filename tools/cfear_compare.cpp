// cfear_compare: CFEAR against the registrations a PCL user would try instead (ICP, GICP,
// NDT, NDT-2D), in one odometry pipeline with only the registration swapped, on the same
// scans: accuracy against ground truth, median time per scan, failures. Each PCL method gets
// a small parameter sweep first (on the input's first scans) and keeps its best setting.
#include <pcl/console/print.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/render/plots.h"
#include "cfear/render/x_display.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"
#include "comparison.h"
#include "median.h"
#include "staged_output.h"

namespace fs = std::filesystem;
using cfear::cli::Contender;

namespace {

const char* kUsage = R"(usage: cfear_compare INPUT [INPUT ...] --out FOLDER [options]

INPUT is one of
  FOLDER              a dataset folder with ground truth (Oxford, Boreas, MulRan)
  sim:SCENE[:M]       a simulated drive: urban, suburban, highway, forest, corridor, of M
                      metres (default 2000)
  sim-along:CSV       a simulated drive along a real Oxford radar_odometry.csv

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
  --help              this text

Every method shares the pipeline of cfear-ctf-s10 for the dataset (k-strongest filter,
motion compensation, keyframe rule, constant-velocity guess, plausibility check, 10
keyframes); CFEAR presets use their own published settings. Times are the median wall time
of one scan through the whole pipeline (decoding excluded), single thread.

Writes comparison.md (every table), and per input a folder with results.csv, sweep.csv,
the trajectory of each method (KITTI format), ground_truth_kitti.txt and
accuracy_vs_time.png.
)";

struct Input {
  std::string label, description;
  std::unique_ptr<cfear::ScanSequence> sequence;
};

Input openInput(const std::string& spec, std::uint32_t seed) {
  Input in;
  if (spec.rfind("sim:", 0) == 0 || spec.rfind("sim-along:", 0) == 0) {
    cfear::sim::SimulationParams sim;
    sim.seed = seed;
    if (spec.rfind("sim-along:", 0) == 0) {
      sim.trajectory_csv = spec.substr(10);
      in.label = "sim_along_" + fs::path(sim.trajectory_csv).stem().string();
      in.description = "simulated drive along " + fs::path(sim.trajectory_csv).filename().string();
    } else {
      std::string rest = spec.substr(4);
      const auto colon = rest.find(':');
      sim.scene = cfear::sim::sceneFromName(rest.substr(0, colon));
      if (colon != std::string::npos) {
        char* end = nullptr;
        sim.length_m = std::strtod(rest.c_str() + colon + 1, &end);
        if (*end != '\0' || !(sim.length_m > 0))
          throw cfear::Error(spec, "the drive length must be a positive number of metres");
      }
      char text[64];
      std::snprintf(text, sizeof text, "_%.0fm", sim.length_m);
      in.label = "sim_" + cfear::sim::sceneName(sim.scene) + text;
      in.description = "simulated " + cfear::sim::sceneName(sim.scene) + " drive";
    }
    in.sequence = std::make_unique<cfear::sim::SimulatedSequence>(sim);
  } else {
    in.sequence = cfear::openScanSequence(spec, cfear::DatasetKind::kAuto);
    in.label = fs::path(spec).lexically_normal().filename().string();
    if (in.label.empty() || in.label == ".")
      in.label = fs::absolute(spec).lexically_normal().parent_path().filename().string();
    in.description = "real " + cfear::datasetKindName(in.sequence->kind()) + " scans";
  }
  if (!in.sequence->groundTruth())
    throw cfear::Error(spec, "no ground truth: cannot measure accuracy");
  if (in.sequence->size() < 2) throw cfear::Error(spec, "fewer than two scans");
  return in;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

Contender pclContender(const cfear::PclMatcherParams& p, const cfear::OdometryConfig& pipeline) {
  Contender c;
  c.method = cfear::pclMethodName(p.method);
  c.setting = cfear::pclSettingText(p);
  c.config = pipeline;
  c.config.preset = c.method;
  c.pcl = p;
  return c;
}

struct Row {
  std::string method, setting;
  bool ours = false;
  cfear::cli::Accuracy accuracy;
  double median_ms = 0;
  std::size_t fallbacks = 0, scans = 0;
  std::string error;
};

Row rowOf(const Contender& c, const cfear::Trajectory& gt) {
  Row r{c.method,
        c.setting,
        !c.pcl,
        cfear::cli::accuracyOf(c, gt),
        cfear::cli::medianOf(c.ms_per_scan),
        c.fallbacks,
        c.ms_per_scan.size(),
        c.error};
  return r;
}

// The sweep's score: translation error, lower is better; a pipeline that stopped is worst.
// Ties go to fewer fallbacks.
double score(const Row& r) {
  return std::isfinite(r.accuracy.translation) ? r.accuracy.translation : 1e300;
}

std::string fixed(double v, int decimals) {  // as printf's %.*f, "nan" included
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}
// For the tables: a dash where there is no value.
std::string number(double v, int decimals) { return std::isfinite(v) ? fixed(v, decimals) : "-"; }

void writeMarkdownTable(std::ostream& o, const std::vector<Row>& rows, bool drift,
                        double reference_ms) {
  o << (drift ? "| method | setting | drift % | deg/100 m |"
              : "| method | setting | error m/pair | error deg/pair |")
    << " median ms/scan | time vs cfear-ctf-s10 | fallbacks | pairs off >1 m or >2 deg |\n";
  o << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Row& r : rows) {
    const int d = drift ? 2 : 3;
    std::string gross = std::to_string(r.accuracy.gross_pairs);
    if (!r.error.empty()) gross = "(" + r.error + ")";
    o << "| " << r.method << " | " << r.setting << " | " << number(r.accuracy.translation, d)
      << " | " << number(r.accuracy.rotation, d) << " | " << number(r.median_ms, 2) << " | "
      << (reference_ms > 0 ? number(r.median_ms / reference_ms, 1) + "x" : "-") << " | "
      << r.fallbacks << " | " << gross << " |\n";
  }
}

void writeCsv(const fs::path& path, const std::vector<Row>& rows, double reference_ms) {
  cfear::writeTextFileAtomically(path.string(), [&](std::ostream& o) {
    o << "method,setting,metric,translation,rotation,median_ms_per_scan,time_ratio_to_cfear_ctf_"
         "s10,fallbacks,gross_pairs,"
         "scans,error\n";
    for (const Row& r : rows) {
      o << r.method << ",\"" << r.setting << "\","
        << (r.accuracy.drift ? "kitti_drift" : "pair_rpe") << ','
        << fixed(r.accuracy.translation, 6) << ',' << fixed(r.accuracy.rotation, 6) << ','
        << fixed(r.median_ms, 4) << ','
        << fixed(reference_ms > 0 ? r.median_ms / reference_ms : 0.0, 4) << ',' << r.fallbacks
        << ',' << r.accuracy.gross_pairs << ',' << r.scans << ",\"" << r.error << "\"\n";
    }
  });
}

std::string machineText() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  int cores = 0;
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0 && cores++ == 0) model = line.substr(line.find(':') + 2);
  }
  utsname u{};
  uname(&u);
  return model + ", " + std::to_string(cores) + " cores, " + u.sysname + " " + u.release;
}

struct CompareSettings {
  std::size_t tune_scans = 400;
  bool sweep = true, plot = true, quiet = false;
};

// The best setting of each PCL method in a sweep (indices into `swept`): lowest translation
// error, ties to fewer fallbacks.
std::vector<std::size_t> bestSettings(const std::vector<Contender>& swept,
                                      const std::vector<Row>& rows,
                                      const std::vector<std::string>& pcl_methods) {
  std::vector<std::size_t> best;
  for (const auto& name : pcl_methods) {
    std::size_t winner = swept.size();
    for (std::size_t i = 0; i < swept.size(); ++i) {
      if (swept[i].method != name) continue;
      if (winner == swept.size() || score(rows[i]) < score(rows[winner]) ||
          (score(rows[i]) == score(rows[winner]) && rows[i].fallbacks < rows[winner].fallbacks))
        winner = i;
    }
    if (winner < swept.size()) best.push_back(winner);
  }
  return best;
}

std::vector<Contender*> pointersTo(std::vector<Contender>& a, std::vector<Contender>* b = nullptr) {
  std::vector<Contender*> all;
  for (auto& c : a) all.push_back(&c);
  if (b)
    for (auto& c : *b) all.push_back(&c);
  return all;
}

// One input: the sweep, the final run, the files in `folder`; returns its markdown section.
std::string compareOnInput(Input& in, std::size_t n, const std::vector<std::string>& presets,
                           const std::vector<std::string>& pcl_methods,
                           const CompareSettings& settings, const fs::path& folder) {
  const cfear::Trajectory& gt = *in.sequence->groundTruth();
  const cfear::OdometryConfig pipeline = cfear::presetConfig("cfear-ctf-s10", in.sequence->kind());
  fs::create_directories(folder);

  std::vector<Contender> swept;  // every PCL setting
  for (const auto& name : pcl_methods) {
    std::vector<cfear::PclMatcherParams> sweep = cfear::pclSweep(*cfear::pclMethodFromName(name));
    if (!settings.sweep) sweep.resize(1);
    for (const auto& p : sweep) swept.push_back(pclContender(p, pipeline));
  }
  std::vector<Contender> ours;
  for (const auto& name : presets) {
    Contender c;
    c.method = name;
    c.setting = "published";
    c.config = cfear::presetConfig(name, in.sequence->kind());
    ours.push_back(std::move(c));
  }

  // 1. The sweep on the first scans. An input no longer than that is run once, with ours and
  //    every setting together; otherwise the best settings then run the whole input with ours.
  const std::size_t tune_n = std::min(n, settings.tune_scans);
  const bool swept_whole = tune_n == n;
  if (swept_whole)
    cfear::cli::runLockstep(*in.sequence, n, pointersTo(ours, &swept), in.label, settings.quiet);
  else if (!swept.empty())
    cfear::cli::runLockstep(*in.sequence, tune_n, pointersTo(swept), in.label + " (sweep)",
                            settings.quiet);
  std::vector<Row> sweep_rows;
  for (const auto& c : swept) sweep_rows.push_back(rowOf(c, gt));
  std::vector<Contender> chosen;  // the winners, run again over the whole input
  std::vector<const Contender*> table;
  for (const Contender& c : ours) table.push_back(&c);
  if (swept_whole) {
    for (const std::size_t i : bestSettings(swept, sweep_rows, pcl_methods))
      table.push_back(&swept[i]);
  } else {
    for (const std::size_t i : bestSettings(swept, sweep_rows, pcl_methods))
      chosen.push_back(pclContender(*swept[i].pcl, pipeline));
    cfear::cli::runLockstep(*in.sequence, n, pointersTo(ours, &chosen), in.label, settings.quiet);
    for (const Contender& c : chosen) table.push_back(&c);
  }

  // 2. The table: ours, then each PCL method with its best setting; trajectories beside it.
  std::vector<Row> rows;
  for (const Contender* c : table) {
    rows.push_back(rowOf(*c, gt));
    if (!c->odometry->trajectory().empty())
      cfear::writeTrajectory((folder / (c->method + "_kitti.txt")).string(),
                             c->odometry->trajectory(), cfear::TrajectoryFormat::kKitti);
  }
  const cfear::Trajectory gt_used(gt.begin(), gt.begin() + static_cast<std::ptrdiff_t>(n));
  cfear::writeTrajectory((folder / "ground_truth_kitti.txt").string(), gt_used,
                         cfear::TrajectoryFormat::kKitti);
  double reference_ms = 0;
  for (const Row& r : rows)
    if (r.method == "cfear-ctf-s10") reference_ms = r.median_ms;
  const bool drift = !rows.empty() && rows.front().accuracy.drift;

  std::ostringstream md;
  char heading[256];
  std::snprintf(heading, sizeof heading, "\n## %s: %s, %zu scans, %.0f m\n\n", in.label.c_str(),
                in.description.c_str(), n, cfear::pathLength_m(gt_used));
  md << heading
     << (drift ? "KITTI drift (100-800 m segments).\n\n"
               : "Mean relative pose error per consecutive scan pair.\n\n");
  writeMarkdownTable(md, rows, drift, reference_ms);
  if (!sweep_rows.empty()) {
    md << "\nSweep"
       << (swept_whole ? " (the whole input)" : " (first " + std::to_string(tune_n) + " scans)")
       << ", each PCL method keeps its best translation error:\n\n";
    writeMarkdownTable(md, sweep_rows, sweep_rows.front().accuracy.drift, 0);
  }
  writeCsv(folder / "results.csv", rows, reference_ms);
  writeCsv(folder / "sweep.csv", sweep_rows, 0);

  if (settings.plot) {
    cfear::render::EnsureXDisplay display;
    std::vector<cfear::render::MethodPoint> points;
    for (const Row& r : rows)
      points.push_back({r.method, r.median_ms, r.accuracy.translation, r.ours});
    cfear::render::renderAccuracyVsTime(
        points, drift ? "translation drift (%)" : "mean error per scan pair (m)",
        in.label + ": accuracy against time per scan", (folder / "accuracy_vs_time.png").string());
  }
  return md.str();
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv,
                              {"--out", "--methods", "--tune-scans", "--max-scans", "--seed"},
                              {"--no-sweep", "--no-plot", "--force", "--quiet", "--help"});
  if (args.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (args.positional().empty()) throw cfear::Error("", "expected at least one input (see --help)");
  if (!args.has("--out")) throw cfear::Error("", "--out FOLDER is required");
  CompareSettings settings;
  const int tune_scans = args.integer("--tune-scans", 400);
  if (tune_scans < 2) throw cfear::Error("", "--tune-scans must be at least 2");
  settings.tune_scans = static_cast<std::size_t>(tune_scans);
  settings.sweep = !args.has("--no-sweep");
  settings.plot = !args.has("--no-plot");
  settings.quiet = args.has("--quiet");
  const int max_scans = args.integer("--max-scans", 0);
  if (args.has("--max-scans") && max_scans < 2)
    throw cfear::Error("", "--max-scans must be at least 2");
  const auto seed = static_cast<std::uint32_t>(std::max(0, args.integer("--seed", 7)));

  std::vector<std::string> presets, pcl_methods;
  const std::vector<std::string> methods =
      args.has("--methods") ? splitList(args.text("--methods", "")) : [] {
        std::vector<std::string> all = cfear::presetNames();
        for (const char* m : {"pcl-icp", "pcl-gicp", "pcl-ndt", "pcl-ndt2d"}) all.push_back(m);
        return all;
      }();
  if (methods.empty()) throw cfear::Error("", "--methods names no method");
  const std::vector<std::string> known_presets = cfear::presetNames();
  for (const auto& m : methods) {
    if (cfear::pclMethodFromName(m))
      pcl_methods.push_back(m);
    else if (std::find(known_presets.begin(), known_presets.end(), m) != known_presets.end())
      presets.push_back(m);
    else
      throw cfear::Error("", "--methods: unknown method '" + m + "'");
  }

  // Open every input before any work, so a bad one fails at once.
  std::vector<Input> inputs;
  for (const auto& spec : args.positional()) inputs.push_back(openInput(spec, seed));
  cfear::cli::StagedOutput output(args.text("--out", ""), args.has("--force"));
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

  for (Input& in : inputs) {
    const std::size_t n =
        max_scans > 0 ? std::min<std::size_t>(max_scans, in.sequence->size()) : in.sequence->size();
    md << compareOnInput(in, n, presets, pcl_methods, settings, out / in.label);
  }
  cfear::writeTextFileAtomically((out / "comparison.md").string(),
                                 [&](std::ostream& o) { o << md.str(); });
  output.commit();
  std::cout << md.str() << "\ncfear_compare: results in " << output.destination().string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_compare", run, argc, argv); }
