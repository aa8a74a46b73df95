// cfear_study: an evaluation study (many sequences x many settings) as one command: plan it,
// run it here, submit it to Slurm or GNU parallel, and report it as the seed paper does.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/staged_folder.h"
#include "cfear/study/cluster_submit.h"
#include "cfear/study/study_cost.h"
#include "cfear/study/study_report.h"
#include "cfear/study/study_runner.h"
#include "cli_args.h"
#include "study_figures.h"

namespace fs = std::filesystem;

namespace {

// Read by the worker threads: an atomic, lock-free so that the handler may set it.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);
void onSignal(int) { g_stop = true; }

const char* kUsage = R"(usage: cfear_study plan STUDY [--out FOLDER]
       cfear_study run STUDY [--jobs N | --task I] [--out FOLDER] [--force] [--quiet]
       cfear_study submit STUDY --slurm [--wait] [--out FOLDER] [-- SBATCH OPTIONS]
       cfear_study submit STUDY --parallel [--jobs N] [--out FOLDER] [-- PARALLEL OPTIONS]
       cfear_study report STUDY|FOLDER [--out FOLDER] [--report FOLDER] [--no-timing]
                          [--no-figures]

STUDY is a YAML study file (docs/study.md): sequences from dataset roots or simulations,
presets and a parameter grid. Each (sequence, setting) is a job with its own results folder,
<output>/jobs/<sequence>/<setting>; a task is one sequence with its settings, run in
lockstep on the same decoded scans. A complete job is never run again; anything else is.

  plan      the jobs and tasks, what is complete, and the CPU time the rest will take
            (rates measured now on the first scans of each dataset)
  run       runs the pending tasks with N worker threads (default 1), or only task I
  submit    --slurm: writes <output>/slurm/study.sbatch, a job array of the pending tasks,
            and runs sbatch (options after --, e.g. -- --partition=cpu --time=4:00:00;
            --wait waits for the array to finish); --parallel: runs the pending tasks
            through GNU parallel with N slots (options after --, e.g. -- --sshloginfile H)
  report    tables (Markdown and CSV) and figures of a study's complete jobs, or of a
            folder of job folders (also the seed authors' published runs, job_N/pars.txt),
            and a pyboreas predictions folder (pyboreas/<setting>/<sequence>.txt)

options:
  --out FOLDER   the study's results folder (default: the study file's 'output')
  --report DIR   where report writes (default <results folder>/report)
  --jobs N       worker threads (run) or parallel slots (submit --parallel)
  --task I       run only task I (what each Slurm array task does)
  --force        run again jobs whose complete results were made with another configuration,
                 or whose staging folder another host left (submit passes it on)
  --wait         submit --slurm: wait until every array task has finished
  --no-timing    report: leave out time per scan (two runs' reports then agree digit by digit)
  --no-figures   report: no figures
  --quiet        no progress lines
  --help, -h     this text
  --version      the library version
)";

std::string hours(double seconds) {
  char text[64];
  std::snprintf(text, sizeof text, seconds < 3600 ? "%.1f min" : "%.2f h",
                seconds < 3600 ? seconds / 60 : seconds / 3600);
  return text;
}

int plan(const cfear::study::StudyPlan& p) {
  const auto cost = cfear::study::estimateCost(p);
  std::printf("study %s: %zu sequences x %zu settings = %zu jobs in %zu tasks\nresults in %s\n\n",
              p.study.name.c_str(), p.sequences.size(), p.settings.size(), p.jobCount(),
              p.tasks.size(), p.output.c_str());
  std::printf("| sequence | dataset | scans |\n| --- | --- | --- |\n");
  for (std::size_t q = 0; q < p.sequences.size(); ++q)
    std::printf("| %s | %s | %zu |\n", p.sequences[q].label.c_str(), p.sequences[q].dataset.c_str(),
                cost.scans[q]);
  std::printf("\nsettings:");
  for (const auto& s : p.settings) std::printf(" %s", s.name().c_str());
  std::printf("\n\nmeasured here on the first %zu scans of each dataset's first sequence:\n",
              cost.measured_scans);
  for (const auto& [dataset, rates] : cost.rates) {
    std::printf("  %s: decoding %.2f ms per scan", dataset.c_str(), rates.read_ms);
    for (const auto& [preset, ms] : rates.preset_ms)
      std::printf(", %s %.2f ms", preset.c_str(), ms);
    std::printf("\n");
  }
  std::printf(
      "\n%zu jobs complete, %zu pending in %zu tasks: about %s of CPU (%s if every job decoded "
      "its own scans)\n",
      cost.jobs_complete, cost.jobs_pending, cost.tasks_pending,
      hours(cost.cpu_seconds_pending).c_str(), hours(cost.cpu_seconds_without_lockstep).c_str());
  return 0;
}

int runStudy(const cfear::study::StudyPlan& p, const cfear::cli::Args& args) {
  std::vector<std::size_t> tasks;
  if (args.has("--task")) {
    const int task = args.integer("--task", -1);
    if (task < 0 || static_cast<std::size_t>(task) >= p.tasks.size())
      throw cfear::Error(p.study.file, "--task " + args.text("--task", "") + ": the study has " +
                                           std::to_string(p.tasks.size()) + " tasks (0 to " +
                                           std::to_string(p.tasks.size() - 1) + ")");
    tasks.push_back(static_cast<std::size_t>(task));
  } else {  // every task: one whose jobs are complete only counts them
    for (std::size_t t = 0; t < p.tasks.size(); ++t) tasks.push_back(t);
  }
  const int workers = args.integer("--jobs", 1);
  if (workers < 1) throw cfear::Error("", "--jobs must be at least 1");
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);  // what Slurm sends at a time limit or scancel
  cfear::study::RunOptions options;
  options.force = args.has("--force");
  options.should_stop = [] { return g_stop.load(); };
  const bool quiet = args.has("--quiet");
  options.say = [quiet](const std::string& line) {
    if (!quiet) cfear::cli::say(line);
  };
  const auto outcome = cfear::study::runTasks(p, tasks, workers, options);
  std::printf("cfear_study: %zu tasks, %zu jobs run, %zu already complete, %zu failed%s\n",
              outcome.tasks, outcome.jobs_run, outcome.jobs_skipped, outcome.failures.size(),
              outcome.interrupted ? " (interrupted: run it again to finish)" : "");
  for (const auto& f : outcome.failures)
    std::fprintf(stderr, "cfear_study: failed: %s\n", f.c_str());
  if (outcome.interrupted) return 130;
  return outcome.failures.empty() ? 0 : 1;
}

int submit(const cfear::study::StudyPlan& p, const cfear::cli::Args& args,
           const std::vector<std::string>& passed) {
  if (args.has("--slurm") == args.has("--parallel"))
    throw cfear::Error("", "submit needs --slurm or --parallel");
  const auto tasks = cfear::study::pendingTasks(p);
  if (tasks.empty()) {
    std::printf("cfear_study: every job of %s is complete; nothing to submit\n",
                p.study.name.c_str());
    return 0;
  }
  const std::string binary = fs::read_symlink("/proc/self/exe").string();
  std::printf("cfear_study: %zu pending tasks of %zu\n", tasks.size(), p.tasks.size());
  std::fflush(stdout);
  if (args.has("--slurm")) {
    std::vector<std::string> options = passed;
    if (args.has("--wait")) options.insert(options.begin(), "--wait");
    return cfear::study::submitSlurm(p, binary, tasks, args.has("--force"), options);
  }
  const int slots =
      args.integer("--jobs", std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  if (slots < 1) throw cfear::Error("", "--jobs must be at least 1");
  return cfear::study::runGnuParallel(p, binary, tasks, slots, args.has("--force"), passed);
}

int report(const std::string& input, const cfear::cli::Args& args) {
  std::vector<cfear::study::JobResult> jobs;
  cfear::study::ReportOptions options;
  options.timing = !args.has("--no-timing");
  fs::path out;
  if (fs::is_directory(input)) {
    if (args.has("--out"))
      throw cfear::Error(input, "--out names a study's results folder; give the folder itself");
    if (!args.has("--report") && !fs::is_directory(fs::path(input) / "jobs"))
      throw cfear::Error(input,
                         "not a study's results folder: name the report folder with --report");
    jobs = cfear::study::readResultsFolder(input, options.missing);
    options.title = "report of " + fs::path(input).lexically_normal().filename().string();
    out = args.text("--report", (fs::path(input) / "report").string());
  } else {
    const auto p = cfear::study::planStudy(
        cfear::study::readStudyFile(input),
        args.has("--out") ? fs::absolute(args.text("--out", "")).string() : "");
    jobs = cfear::study::readStudyResults(p, options.missing);
    options.title = "study " + p.study.name;
    out = args.text("--report", (p.output / "report").string());
  }
  if (jobs.empty()) throw cfear::Error(input, "no job has complete results yet");
  cfear::StagedFolder folder(out.string(), true);  // a report is made anew from the jobs
  const fs::path stage = folder.begin();
  const auto write = [&](const std::string& name, const std::string& text) {
    cfear::writeTextFileAtomically((stage / name).string(), [&](std::ostream& o) { o << text; });
  };
  const std::string md = cfear::study::reportMarkdown(jobs, options);
  write("report.md", md);
  write("summary.csv", cfear::study::summaryCsv(cfear::study::summarise(jobs), options.timing));
  write("sequences.csv", cfear::study::sequencesCsv(jobs, options.timing));
  for (const auto& j : jobs) {  // pyboreas reads a folder of <sequence>.txt per method
    const fs::path prediction = fs::path(j.folder) / (j.sequence + ".txt");
    if (!fs::exists(prediction)) continue;
    fs::create_directories(stage / "pyboreas" / j.setting);
    fs::copy_file(prediction, stage / "pyboreas" / j.setting / (j.sequence + ".txt"));
  }
  if (!args.has("--no-figures")) drawStudyFigures(jobs, options.timing, stage);
  folder.commit();
  std::cout << md << "\ncfear_study: report in " << folder.destination().string() << "\n";
  if (!options.missing.empty())
    std::fprintf(stderr, "cfear_study: %zu jobs without complete results are left out\n",
                 options.missing.size());
  return 0;
}

int run(int argc, char** argv) {
  // Everything after "--" goes to sbatch or parallel untouched.
  std::vector<std::string> passed;
  int own = argc;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--") {
      own = i;
      for (int k = i + 1; k < argc; ++k) passed.emplace_back(argv[k]);
      break;
    }
  const cfear::cli::Args args(
      own, argv, kUsage, {"--out", "--jobs", "--task", "--report"},
      {"--force", "--quiet", "--slurm", "--parallel", "--wait", "--no-timing", "--no-figures"});
  if (args.helpShown()) return 0;
  const auto& words = args.positional();
  if (words.size() != 2)
    throw cfear::Error("", "expected a command (plan, run, submit, report) and a study file");
  const std::string& command = words[0];
  if (!passed.empty() && command != "submit")
    throw cfear::Error("", "options after -- are for submit only");
  if (command == "report") return report(words[1], args);
  if (command != "plan" && command != "run" && command != "submit")
    throw cfear::Error("", "unknown command '" + command + "' (plan, run, submit, report)");
  const auto p = cfear::study::planStudy(
      cfear::study::readStudyFile(words[1]),
      args.has("--out") ? fs::absolute(args.text("--out", "")).string() : "");
  if (command == "plan") return plan(p);
  if (command == "run") return runStudy(p, args);
  return submit(p, args, passed);
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_study", run, argc, argv); }
