#include "cfear/study/study_cost.h"

#include <algorithm>
#include <memory>

#include "cfear/eval/statistics.h"
#include "cfear/run/lockstep.h"

namespace cfear::study {

CostEstimate estimateCost(const StudyPlan& plan, std::size_t measure_scans) {
  CostEstimate cost;
  cost.measured_scans = measure_scans;
  std::vector<std::string> presets = plan.study.presets;
  for (std::size_t q = 0; q < plan.sequences.size(); ++q) {
    const StudySequence& s = plan.sequences[q];
    const OpenedInput input = openInput(s.input);
    const std::size_t n = plan.study.max_scans > 0
                              ? std::min(plan.study.max_scans, input.sequence->size())
                              : input.sequence->size();
    cost.scans.push_back(n);
    if (cost.rates.count(s.dataset)) continue;
    // The first sequence of each dataset: decode and run every preset on its first scans.
    std::vector<std::unique_ptr<RadarOdometry>> pipelines;
    std::vector<LockstepRun> runs(presets.size());
    std::vector<LockstepRun*> pointers;
    for (std::size_t p = 0; p < presets.size(); ++p) {
      pipelines.push_back(
          std::make_unique<RadarOdometry>(presetConfig(presets[p], input.sequence->kind())));
      runs[p].odometry = pipelines.back().get();
      pointers.push_back(&runs[p]);
    }
    std::vector<double> read_ms;
    LockstepHooks hooks;
    hooks.read_ms = &read_ms;
    runLockstep(*input.sequence, std::min(n, measure_scans), pointers, hooks);
    DatasetRates& rates = cost.rates[s.dataset];
    rates.read_ms = read_ms.empty() ? 0.0 : medianOf(read_ms);
    for (std::size_t p = 0; p < presets.size(); ++p)
      rates.preset_ms[presets[p]] =
          runs[p].ms_per_scan.empty() ? 0.0 : medianOf(runs[p].ms_per_scan);
  }
  for (const StudyTask& task : plan.tasks) {
    const StudySequence& s = plan.sequences[task.sequence];
    const DatasetRates& rates = cost.rates[s.dataset];
    const double n = static_cast<double>(cost.scans[task.sequence]);
    std::size_t pending = 0;
    for (std::size_t k : task.settings) {
      if (jobState(plan, task.sequence, k) == JobState::kComplete) {
        ++cost.jobs_complete;
        continue;
      }
      ++pending;
      const double job_s = n * rates.preset_ms.at(plan.settings[k].preset) / 1000.0;
      cost.cpu_seconds_pending += job_s;
      cost.cpu_seconds_without_lockstep += job_s + n * rates.read_ms / 1000.0;
    }
    cost.jobs_pending += pending;
    if (pending > 0) {
      ++cost.tasks_pending;
      cost.cpu_seconds_pending += n * rates.read_ms / 1000.0;
    }
  }
  return cost;
}

}  // namespace cfear::study
