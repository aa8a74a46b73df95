#include "cfear/study/study_runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "cfear/error.h"
#include "cfear/eval/statistics.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/staged_folder.h"
#include "cfear/run/lockstep.h"
#include "cfear/run/run_results.h"

namespace fs = std::filesystem;

namespace cfear::study {
namespace {

// One job of a task while it runs.
struct RunningJob {
  std::size_t setting = 0;
  OdometryConfig config;
  std::unique_ptr<StagedFolder> folder;
  std::unique_ptr<ScanReportCsvWriter> csv;
  std::unique_ptr<RadarOdometry> odometry;
  LockstepRun run;
};

void tell(const RunOptions& options, const std::string& line) {
  if (options.say) options.say(line);
}

// Each job of a task keeps its scans.csv open while the settings run in lockstep: raise the
// soft limit of open files as far as the hard one allows, and refuse a task that would still
// pass it (it would fail job by job with "Too many open files" halfway).
void ensureOpenFiles(std::size_t jobs, const std::string& task) {
  constexpr rlim_t kSpare = 64;  // the scans being decoded, the tool's own, the libraries'
  const rlim_t needed = static_cast<rlim_t>(jobs) + kSpare;
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY ||
      limit.rlim_cur >= needed)
    return;
  if (limit.rlim_max == RLIM_INFINITY || limit.rlim_max >= needed) {
    limit.rlim_cur = needed;
    if (::setrlimit(RLIMIT_NOFILE, &limit) == 0) return;
  }
  throw Error(task, "runs " + std::to_string(jobs) +
                        " settings in lockstep, each with a file open, over the limit of " +
                        std::to_string(limit.rlim_max) +
                        " open files (ulimit -n); set settings_per_task to at most " +
                        std::to_string(limit.rlim_max > kSpare ? limit.rlim_max - kSpare : 1));
}

}  // namespace

// What lockstep saved, in decodes: a time would be the decode time measured while the
// settings ran beside it on the same cores, which overstates it (on a busy machine: "122.2 s
// saved" by a run of 8.6 s of CPU).
std::string savingLine(const TaskOutcome& o, std::size_t settings_run) {
  char text[256];
  std::snprintf(text, sizeof text,
                "decoded %zu scans once for %zu settings: %zu decodes not repeated (median "
                "%.2f ms each while the settings ran)",
                o.scans, settings_run, settings_run > 1 ? o.scans * (settings_run - 1) : 0,
                o.read_ms_median);
  return text;
}

TaskOutcome runTask(const StudyPlan& plan, std::size_t task_index, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const StudyTask& task = plan.tasks.at(task_index);
  const StudySequence& sequence = plan.sequences.at(task.sequence);
  const std::string name = "task " + std::to_string(task_index) + " (" + sequence.label + ")";
  TaskOutcome outcome;
  std::vector<std::size_t> pending;
  std::vector<bool> rerun;
  for (std::size_t k : task.settings) {
    const JobState state = jobState(plan, task.sequence, k);
    const fs::path folder = plan.jobFolder(task.sequence, k);
    if (state == JobState::kComplete) {
      ++outcome.jobs_skipped;
      continue;
    }
    if (state == JobState::kConflict && !options.force) {  // this job only: the others run
      outcome.failures.push_back(folder.string() +
                                 ": complete results made with another configuration (was the "
                                 "preset changed?); remove the folder or run with --force");
      continue;
    }
    if (state != JobState::kPending)
      tell(options, folder.string() + ": " +
                        (state == JobState::kPartial ? "results of a run that did not complete"
                                                     : "made with another configuration") +
                        "; running it again");
    pending.push_back(k);
    rerun.push_back(state != JobState::kPending);
  }
  if (pending.empty()) return outcome;
  ensureOpenFiles(pending.size(), name);

  const OpenedInput input = openInput(sequence.input);
  const std::size_t n = plan.study.max_scans > 0
                            ? std::min(plan.study.max_scans, input.sequence->size())
                            : input.sequence->size();
  if (n == 0) throw Error(sequence.label, "the sequence has no scans");
  std::vector<std::unique_ptr<RunningJob>> jobs;
  std::vector<LockstepRun*> runs;
  for (std::size_t j = 0; j < pending.size(); ++j) {
    const fs::path folder = plan.jobFolder(task.sequence, pending[j]);
    try {
      auto job = std::make_unique<RunningJob>();
      job->setting = pending[j];
      job->config = settingConfig(plan.settings[job->setting], input.sequence->kind());
      fs::create_directories(folder.parent_path());
      if (options.force)  // every stage goes, also one whose process looks alive
        for (const fs::path& stage : StagedFolder::stagesOf(folder)) {
          std::error_code ec;
          fs::remove_all(stage, ec);
          tell(options, "removed " + stage.string() + " (--force)");
        }
      {  // refuses a live writer on this host; names the stages of other runs
        const StagedFolder probe(folder.string(), true);
        if (probe.leftovers().size() > probe.deadStages().size() && !options.force) {
          outcome.failures.push_back(folder.string() +
                                     ": a run on another host may be writing it (its staging "
                                     "folder is there); left alone (--force runs it here)");
          continue;
        }
        for (const fs::path& dead : probe.deadStages()) {
          std::error_code ec;  // the study owns its job folders: a killed run's stage goes
          fs::remove_all(dead, ec);
          tell(options, "removed " + dead.string() + ", left by a run that was killed");
        }
      }
      // A rerun replaces the old results as a whole: the new folder then appears with one
      // rename, and no kill can leave new status and config files beside an old trajectory.
      if (rerun[j]) fs::remove_all(folder);
      job->folder = std::make_unique<StagedFolder>(folder.string(), false);
      const fs::path stage = job->folder->begin();
      job->csv = std::make_unique<ScanReportCsvWriter>((stage / "scans.csv").string());
      job->odometry = std::make_unique<RadarOdometry>(job->config);
      job->run.odometry = job->odometry.get();
      runs.push_back(&job->run);
      jobs.push_back(std::move(job));
    } catch (const std::exception& e) {
      outcome.failures.push_back(std::string(e.what()));
    }
  }
  if (jobs.empty()) return outcome;
  tell(options,
       name + ": " + std::to_string(n) + " scans, " + std::to_string(jobs.size()) +
           " settings in lockstep" +
           (outcome.jobs_skipped ? ", " + std::to_string(outcome.jobs_skipped) + " already complete"
                                 : ""));
  std::vector<double> read_ms;
  LockstepHooks hooks;
  hooks.read_ms = &read_ms;
  hooks.should_stop = options.should_stop;
  hooks.after_scan = [&](std::size_t i, const PolarScan&) {
    for (auto& job : jobs)
      if (job->run.reports.size() == i + 1) job->csv->write(job->run.reports.back());
    if (options.progress_every_scans > 0 && (i + 1) % options.progress_every_scans == 0 &&
        i + 1 < n)
      tell(options, name + ": " + std::to_string(i + 1) + " of " + std::to_string(n) + " scans");
  };
  const std::size_t done = runLockstep(*input.sequence, n, runs, hooks);
  outcome.scans = done;
  outcome.read_ms_median = read_ms.empty() ? 0.0 : medianOf(read_ms);
  bool all_failed = true;
  for (const LockstepRun* run : runs) all_failed = all_failed && run->failure != nullptr;
  if (done < n && !all_failed) {  // stopped: the jobs' staging folders go with their folders
    outcome.interrupted = true;
    return outcome;
  }
  for (auto& job : jobs) {
    const fs::path folder = job->folder->destination();
    if (job->run.failure) {
      outcome.failures.push_back(folder.string() + ": " + job->run.error);
      continue;
    }
    try {  // one job's results failing to be written fails that job, not the others
      const RunResults results = runResultsOf(sequence.label, job->odometry->trajectory(),
                                              *input.sequence, job->config, n);
      job->csv->commit();
      writeRunResults(job->folder->stage(), results);
      writeTextFileAtomically((job->folder->stage() / "job.txt").string(), [&](std::ostream& o) {
        o << jobDescription(plan, task.sequence, job->setting);
      });
      job->folder->commit();
      ++outcome.jobs_run;
    } catch (const std::exception& e) {
      outcome.failures.push_back(folder.string() + ": " + e.what());
    }
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tell(options, name + ": done in " + std::to_string(static_cast<long>(outcome.seconds + 0.5)) +
                    " s; " + savingLine(outcome, jobs.size()));
  return outcome;
}

StudyOutcome runTasks(const StudyPlan& plan, const std::vector<std::size_t>& tasks, int workers,
                      const RunOptions& options) {
  std::mutex lock;
  RunOptions shared = options;
  shared.say = [&](const std::string& line) {
    const std::lock_guard<std::mutex> guard(lock);
    if (options.say) options.say(line);
  };
  StudyOutcome total;
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < tasks.size();) {
      if (options.should_stop && options.should_stop()) break;
      try {
        const TaskOutcome o = runTask(plan, tasks[i], shared);
        const std::lock_guard<std::mutex> guard(lock);
        ++total.tasks;
        total.jobs_run += o.jobs_run;
        total.jobs_skipped += o.jobs_skipped;
        total.interrupted = total.interrupted || o.interrupted;
        total.failures.insert(total.failures.end(), o.failures.begin(), o.failures.end());
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> guard(lock);
        total.failures.push_back("task " + std::to_string(tasks[i]) + ": " + e.what());
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(workers, static_cast<int>(tasks.size())));
  for (int w = 0; w < n; ++w) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (options.should_stop && options.should_stop()) total.interrupted = true;
  return total;
}

}  // namespace cfear::study
