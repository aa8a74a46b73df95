#pragma once
// A study's report, as the seed paper reports its study: per dataset and setting the drift
// (%, deg/100 m) as the mean over sequences, for Boreas also by pyboreas' protocol, the time
// per scan; per sequence every figure; as Markdown and CSV. And the data of its figures:
// drift against each swept parameter, accuracy against time.
#include <string>
#include <vector>

#include "cfear/study/study_results.h"

namespace cfear::study {

struct ReportOptions {
  bool timing = true;  // false: no time columns, so two runs' reports compare digit by digit
  std::string title = "study";
  std::vector<std::string> missing;  // jobs without complete results, listed in the report
};

// One row per dataset and setting: means over that dataset's sequences.
struct SettingSummary {
  std::string dataset, setting, preset;
  std::vector<std::pair<std::string, std::string>> values;
  std::size_t sequences = 0, with_drift = 0;  // sequences, and those long enough for drift
  std::size_t with_ground_truth = 0, with_pyboreas = 0;
  double drift_percent = 0, drift_deg_per_100m = 0;        // KITTI, mean over sequences
  double pyboreas_percent = 0, pyboreas_deg_per_100m = 0;  // Boreas only
  bool pyboreas = false;
  double ate_m = 0;       // mean ATE RMSE over the sequences with ground truth
  double median_ms = -1;  // median over sequences of each job's median time per scan
};
std::vector<SettingSummary> summarise(const std::vector<JobResult>& jobs);

std::string reportMarkdown(const std::vector<JobResult>& jobs, const ReportOptions& options);
std::string summaryCsv(const std::vector<SettingSummary>& rows, bool timing);
std::string sequencesCsv(const std::vector<JobResult>& jobs, bool timing);

// Drift against one swept parameter: one series per dataset and preset, each point the mean
// drift over every job with that value (all sequences, all values of the other parameters).
struct SweepSeries {
  std::string name;
  std::vector<double> x, y;
};
struct SweepFigure {
  std::string key;                    // the parameter
  std::vector<std::string> x_labels;  // set when the values are not numbers (x = 0, 1, ...)
  std::vector<SweepSeries> series;
};
std::vector<SweepFigure> sweepFigures(const std::vector<JobResult>& jobs);

}  // namespace cfear::study
