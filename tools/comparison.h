#pragma once
// cfear_compare's engine: CFEAR's presets and the registrations a PCL user would try instead,
// each in one odometry pipeline that differs only in its ScanMatcher, run in lockstep over the
// same scans (cfear/run/lockstep.h). Each PCL method first gets a small parameter sweep
// on the input's first scans and keeps its best setting (lowest translation error, ties to
// fewer fallbacks); then the winners run the whole input beside CFEAR's presets.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/eval/pair_accuracy.h"
#include "cfear/pose.h"

namespace cfear {

struct ComparisonSettings {
  std::size_t tune_scans = 400;  // the sweep's scans; an input no longer than this is swept whole
  bool sweep = true;             // false: each PCL method keeps the first setting of its sweep
  // Called as the runs go: what runs ("sweep" or "run"), scans done, scans in all.
  std::function<void(const std::string& stage, std::size_t done, std::size_t total)> progress;
};

struct ComparisonRow {
  std::string method, setting;
  bool ours = false;  // one of CFEAR's presets
  Accuracy accuracy;
  double median_ms = 0;  // wall time per scan through the whole pipeline
  std::size_t fallbacks = 0, scans = 0;
  std::string error;  // non-empty if the pipeline stopped
};

struct InputComparison {
  std::size_t scans = 0, tune_scans = 0;
  bool swept_whole = false;         // the sweep was the whole input (then it is the reported run)
  std::vector<ComparisonRow> rows;  // CFEAR's presets, then each PCL method's winner
  std::vector<ComparisonRow> sweep_rows;                         // every PCL setting tried
  std::vector<std::pair<std::string, Trajectory>> trajectories;  // method -> its estimate
  double reference_ms = 0;  // cfear-ctf-s10's median, the tables' time unit (0 if not run)
  bool drift() const { return !rows.empty() && rows.front().accuracy.drift; }
};

// `presets` are CFEAR's (presetNames()), `pcl_methods` PCL's ("pcl-icp", ...); every PCL
// method runs in the pipeline of cfear-ctf-s10 for the dataset. The sequence needs ground
// truth for its first `scans` scans.
InputComparison compareOnInput(const ScanSequence& sequence, std::size_t scans,
                               const std::vector<std::string>& presets,
                               const std::vector<std::string>& pcl_methods,
                               const ComparisonSettings& settings);

// The table of cfear_compare: accuracy, median ms per scan, the ratio to `reference_ms` (a
// dash if 0), fallbacks, and pairs off by more than 1 m or 2 degrees.
std::string comparisonTable(const std::vector<ComparisonRow>& rows, bool drift,
                            double reference_ms);
void writeComparisonCsv(const std::string& path, const std::vector<ComparisonRow>& rows,
                        double reference_ms);

}  // namespace cfear
