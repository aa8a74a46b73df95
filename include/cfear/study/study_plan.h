#pragma once
// A study expanded into jobs, one per (sequence, setting), grouped into tasks: a task is one
// sequence and some of its settings, run in lockstep on the same decoded scans
// (odometry/lockstep.h), so a grid of S settings decodes each scan once, not S times. Tasks
// are what a worker, a GNU parallel slot or a Slurm array task runs; their order and content
// depend only on the study file, so every machine numbers them alike.
//
// Job folder: <output>/jobs/<sequence label>/<setting name>, holding what cfear_odometry
// writes (run_results.h) plus job.txt (study, dataset, sequence, setting). A job is complete
// when its status.txt says "status complete" and its config.txt is the setting's
// configuration; a complete job is skipped, anything else runs again.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "cfear/study/setting.h"
#include "cfear/study/study_file.h"
#include "cfear/study/study_sequences.h"

namespace cfear::study {

struct StudyTask {
  std::size_t sequence = 0;           // index into StudyPlan::sequences
  std::vector<std::size_t> settings;  // indices into StudyPlan::settings
};

struct StudyPlan {
  StudyDefinition study;
  std::vector<StudySequence> sequences;
  std::vector<Setting> settings;
  std::vector<StudyTask> tasks;
  std::filesystem::path output;
  std::filesystem::path jobFolder(std::size_t sequence, std::size_t setting) const;
  std::size_t jobCount() const { return sequences.size() * settings.size(); }
};

// Selects the sequences, expands the grid and checks every setting against every dataset of
// the study (an out-of-range value fails here, before any work, naming the study file).
// `output` overrides the study's output folder when not empty.
StudyPlan planStudy(const StudyDefinition& study, const std::string& output = "");

enum class JobState {
  kPending,   // no results yet (or only a killed run's staging folder)
  kComplete,  // status complete, same configuration: skipped
  kPartial,   // results of a run that did not complete: run again
  kConflict,  // complete, but made with another configuration: refused unless forced
};
JobState jobState(const StudyPlan& plan, std::size_t sequence, std::size_t setting);
// The configuration a job runs with, as config.txt holds it.
std::string jobConfigText(const StudyPlan& plan, std::size_t sequence, std::size_t setting);

// job.txt: "key value" lines naming the job, read by the report.
std::string jobDescription(const StudyPlan& plan, std::size_t sequence, std::size_t setting);

}  // namespace cfear::study
