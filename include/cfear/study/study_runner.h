#pragma once
// Runs a study's tasks (study_plan.h): each task opens its sequence once and runs its
// pending settings in lockstep on the same decoded scans; every job's results are written into
// a staging folder beside its folder and appear, with one rename, only when complete
// (io/staged_folder.h; a rerun first removes the incomplete old folder), so a task killed at any
// moment leaves no half-written job folder, and the next run redoes exactly the jobs that are
// not complete. A job that cannot run (made with another configuration, staged by another
// host, its pipeline failing) is a failure line; the task's other jobs go on.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cfear/study/study_plan.h"

namespace cfear::study {

struct RunOptions {
  bool force = false;                           // rerun jobs made with another configuration
  std::function<bool()> should_stop;            // polled before every scan (signals)
  std::function<void(const std::string&)> say;  // one line per event (thread-safe to call)
  std::size_t progress_every_scans = 500;       // a progress line every N scans of a task
};

struct TaskOutcome {
  std::size_t jobs_run = 0, jobs_skipped = 0;
  std::size_t scans = 0;              // decoded once for all its settings
  double read_ms_median = 0;          // per scan: decoding (rendering, for a simulation)
  double seconds = 0;                 // wall time of the task
  bool interrupted = false;           // stopped by should_stop: its running jobs were dropped
  std::vector<std::string> failures;  // one line per job that failed
};

// Throws cfear::Error when the task cannot start (its sequence cannot be opened, a job made
// with another configuration without `force`); a job whose pipeline throws is a failure line.
TaskOutcome runTask(const StudyPlan& plan, std::size_t task, const RunOptions& options);

struct StudyOutcome {
  std::size_t tasks = 0, jobs_run = 0, jobs_skipped = 0;
  std::vector<std::string> failures;  // failed jobs and tasks that could not start
  bool interrupted = false;
};

// The tasks listed (indices into plan.tasks), by `workers` threads; one task's failure does
// not stop the others.
StudyOutcome runTasks(const StudyPlan& plan, const std::vector<std::size_t>& tasks, int workers,
                      const RunOptions& options);

// "decoded 4000 scans once for 4 settings (12.3 ms per scan): 148 s of decoding saved".
std::string savingLine(const TaskOutcome& outcome, std::size_t settings_run);

}  // namespace cfear::study
