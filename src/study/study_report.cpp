#include "cfear/study/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "cfear/eval/statistics.h"

namespace cfear::study {
namespace {

std::string format(const char* pattern, double v) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

bool hasDrift(const JobResult& j) { return j.has_ground_truth && !j.drift.segments.empty(); }

bool isNumber(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(v);
}

}  // namespace

std::vector<SettingSummary> summarise(const std::vector<JobResult>& jobs) {
  std::vector<SettingSummary> rows;
  std::map<std::pair<std::string, std::string>, std::vector<const JobResult*>> groups;
  for (const JobResult& j : jobs) {
    auto& group = groups[{j.dataset, j.setting}];
    if (group.empty()) rows.push_back({j.dataset, j.setting, j.preset, j.values});
    group.push_back(&j);
  }
  for (SettingSummary& row : rows) {
    std::vector<double> ms;
    for (const JobResult* j : groups[{row.dataset, row.setting}]) {
      ++row.sequences;
      if (j->median_ms >= 0) ms.push_back(j->median_ms);
      if (!j->has_ground_truth) continue;
      ++row.with_ground_truth;
      row.ate_m += j->errors.ate_rmse_m;
      if (!hasDrift(*j)) continue;
      ++row.with_drift;
      row.drift_percent += j->drift.translation_percent;
      row.drift_deg_per_100m += j->drift.rotation_deg_per_100m;
      if (j->pyboreas && !j->pyboreas->segments.empty()) {
        row.pyboreas = true;
        ++row.with_pyboreas;
        row.pyboreas_percent += j->pyboreas->translation_percent;
        row.pyboreas_deg_per_100m += j->pyboreas->rotation_deg_per_100m;
      }
    }
    const auto mean = [](double& sum, std::size_t n) {
      sum /= static_cast<double>(std::max<std::size_t>(n, 1));
    };
    mean(row.drift_percent, row.with_drift), mean(row.drift_deg_per_100m, row.with_drift);
    mean(row.pyboreas_percent, row.with_pyboreas);
    mean(row.pyboreas_deg_per_100m, row.with_pyboreas);
    mean(row.ate_m, row.with_ground_truth);
    if (!ms.empty()) row.median_ms = medianOf(ms);
  }
  return rows;
}

std::string reportMarkdown(const std::vector<JobResult>& jobs, const ReportOptions& options) {
  const std::vector<SettingSummary> rows = summarise(jobs);
  std::ostringstream md;
  md << "# " << options.title << "\n\n"
     << "Drift: the KITTI odometry metric as the seed's authors evaluate (segments of 100-800 m "
        "starting every 10th frame, pooled within a sequence), then the mean over sequences; "
        "for Boreas also pyboreas' protocol (planar, every 4th frame). ATE: RMSE of positions, "
        "both trajectories relative to their first pose (evo_ape --align_origin).";
  if (options.timing)
    md << " Time: the median over sequences of each run's median wall time per scan, decoding "
          "excluded, single thread; "
       << (jobs.empty() ? std::string("") : jobs.front().timing_source) << ".";
  md << "\n";
  std::set<std::string> datasets;
  std::vector<std::string> order;
  for (const auto& r : rows)
    if (datasets.insert(r.dataset).second) order.push_back(r.dataset);
  for (const std::string& dataset : order) {
    md << "\n## " << dataset
       << ": mean over sequences\n\n| setting | sequences | drift % | deg/100m";
    bool pyboreas = false;
    for (const auto& r : rows) pyboreas = pyboreas || (r.dataset == dataset && r.pyboreas);
    if (pyboreas) md << " | pyboreas % | pyboreas deg/100m";
    md << " | ATE RMSE m";
    if (options.timing) md << " | ms per scan";
    md << " |\n|";
    const int columns = 5 + (pyboreas ? 2 : 0) + (options.timing ? 1 : 0);
    for (int c = 0; c < columns; ++c) md << " --- |";
    md << "\n";
    std::vector<std::string> short_paths, without_truth;
    for (const auto& r : rows) {
      if (r.dataset != dataset) continue;
      md << "| " << r.setting << " | " << r.sequences << " | ";
      if (r.with_drift > 0)
        md << format("%.3f", r.drift_percent) << " | " << format("%.3f", r.drift_deg_per_100m);
      else
        md << "n/a | n/a";
      if (pyboreas)
        md << " | "
           << (r.pyboreas ? format("%.3f", r.pyboreas_percent) + " | " +
                                format("%.3f", r.pyboreas_deg_per_100m)
                          : "n/a | n/a");
      md << " | " << (r.with_ground_truth > 0 ? format("%.3f", r.ate_m) : "n/a");
      if (options.timing) md << " | " << (r.median_ms >= 0 ? format("%.3f", r.median_ms) : "n/a");
      md << " |\n";
      if (r.with_drift < r.with_ground_truth)
        short_paths.push_back(r.setting + ": " +
                              std::to_string(r.with_ground_truth - r.with_drift) + " of " +
                              std::to_string(r.sequences));
      if (r.with_ground_truth < r.sequences)
        without_truth.push_back(r.setting + ": " +
                                std::to_string(r.sequences - r.with_ground_truth) + " of " +
                                std::to_string(r.sequences));
    }
    if (!short_paths.empty()) {
      md << "\nSequences shorter than the first 100 m segment have no drift and are left out of "
            "its mean (";
      for (std::size_t i = 0; i < short_paths.size(); ++i) md << (i ? "; " : "") << short_paths[i];
      md << ").\n";
    }
    if (!without_truth.empty()) {
      md << "\nSequences without ground truth have no drift or ATE and are left out of their "
            "means (";
      for (std::size_t i = 0; i < without_truth.size(); ++i)
        md << (i ? "; " : "") << without_truth[i];
      md << ").\n";
    }
  }
  md << "\n## Every sequence\n\n| dataset | sequence | setting | poses | path m | drift % | "
        "deg/100m | ATE RMSE m | RPE mean m | RPE mean deg";
  if (options.timing) md << " | ms per scan";
  md << " |\n|";
  for (int c = 0; c < 10 + (options.timing ? 1 : 0); ++c) md << " --- |";
  md << "\n";
  for (const JobResult& j : jobs) {
    md << "| " << j.dataset << " | " << j.sequence << " | " << j.setting << " | " << j.poses
       << " | " << (j.has_ground_truth ? format("%.1f", j.path_m) : "n/a") << " | ";
    if (hasDrift(j))
      md << format("%.4f", j.drift.translation_percent) << " | "
         << format("%.4f", j.drift.rotation_deg_per_100m);
    else
      md << "n/a | n/a";
    if (j.has_ground_truth)
      md << " | " << format("%.3f", j.errors.ate_rmse_m) << " | "
         << format("%.4f", j.errors.rpe_mean_m) << " | " << format("%.4f", j.errors.rpe_mean_deg);
    else
      md << " | n/a | n/a | n/a";
    if (options.timing) md << " | " << (j.median_ms >= 0 ? format("%.3f", j.median_ms) : "n/a");
    md << " |\n";
  }
  if (!options.missing.empty()) {
    md << "\n## Jobs without complete results (left out above)\n\n";
    for (const auto& m : options.missing) md << "- " << m << "\n";
  }
  return md.str();
}

namespace {

// The two CSV tables share their columns' rules: an undefined figure is an empty field, never 0;
// drift pairs to 5 decimals; the timing column only when asked for.
constexpr const char* kDriftColumns =
    "translation_percent,rotation_deg_per_100m,pyboreas_translation_percent,"
    "pyboreas_rotation_deg_per_100m,ate_rmse_m";
std::string csvHeader(const std::string& leading_columns, const std::string& trailing_columns,
                      bool timing) {
  return leading_columns + kDriftColumns + trailing_columns + (timing ? ",ms_per_scan" : "") + "\n";
}
// "a,b" to 5 decimals, or "," when the pair is undefined.
std::string figurePair(bool defined, double a, double b) {
  return defined ? format("%.5f", a) + ',' + format("%.5f", b) : std::string(",");
}
std::string optionalFigure(bool defined, const char* printf_format, double value) {
  return defined ? format(printf_format, value) : std::string();
}

}  // namespace

std::string summaryCsv(const std::vector<SettingSummary>& rows, bool timing) {
  std::ostringstream csv;
  csv << csvHeader("dataset,setting,preset,sequences,sequences_with_drift,", "", timing);
  for (const auto& r : rows) {
    csv << r.dataset << ',' << r.setting << ',' << r.preset << ',' << r.sequences << ','
        << r.with_drift << ','
        << figurePair(r.with_drift > 0, r.drift_percent, r.drift_deg_per_100m) << ','
        << figurePair(r.pyboreas, r.pyboreas_percent, r.pyboreas_deg_per_100m) << ','
        << optionalFigure(r.with_ground_truth > 0, "%.5f", r.ate_m);
    if (timing) csv << ',' << optionalFigure(r.median_ms >= 0, "%.4f", r.median_ms);
    csv << "\n";
  }
  return csv.str();
}

std::string sequencesCsv(const std::vector<JobResult>& jobs, bool timing) {
  std::ostringstream csv;
  csv << csvHeader("dataset,sequence,setting,folder,poses,path_m,segments,",
                   ",rpe_mean_m,rpe_mean_deg", timing);
  for (const JobResult& j : jobs) {
    const std::string folder = j.folder.substr(j.folder.find_last_of('/') + 1);
    const bool pyboreas = j.pyboreas && !j.pyboreas->segments.empty();
    csv << j.dataset << ',' << j.sequence << ',' << j.setting << ',' << folder << ',' << j.poses
        << ',' << optionalFigure(j.has_ground_truth, "%.3f", j.path_m) << ','
        << j.drift.segments.size() << ','
        << figurePair(hasDrift(j), j.drift.translation_percent, j.drift.rotation_deg_per_100m)
        << ','
        << figurePair(pyboreas, pyboreas ? j.pyboreas->translation_percent : 0,
                      pyboreas ? j.pyboreas->rotation_deg_per_100m : 0)
        << ',' << optionalFigure(j.has_ground_truth, "%.5f", j.errors.ate_rmse_m) << ','
        << optionalFigure(j.has_ground_truth, "%.5f", j.errors.rpe_mean_m) << ','
        << optionalFigure(j.has_ground_truth, "%.5f", j.errors.rpe_mean_deg);
    if (timing) csv << ',' << optionalFigure(j.median_ms >= 0, "%.4f", j.median_ms);
    csv << "\n";
  }
  return csv.str();
}

std::vector<SweepFigure> sweepFigures(const std::vector<JobResult>& jobs) {
  std::vector<std::string> keys;
  for (const JobResult& j : jobs)
    for (const auto& kv : j.values)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  std::vector<SweepFigure> figures;
  for (const std::string& key : keys) {
    std::vector<std::string> values;  // in the order of the study's grid
    for (const JobResult& j : jobs)
      for (const auto& kv : j.values)
        if (kv.first == key && std::find(values.begin(), values.end(), kv.second) == values.end())
          values.push_back(kv.second);
    if (values.size() < 2) continue;
    SweepFigure figure{key, {}, {}};
    bool numeric = true;
    double v = 0;
    for (const auto& value : values) numeric = numeric && isNumber(value, v);
    if (numeric)
      std::sort(values.begin(), values.end(), [](const std::string& a, const std::string& b) {
        return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
      });
    else
      figure.x_labels = values;
    std::vector<std::string> names;
    std::map<std::string, std::map<std::string, std::pair<double, int>>> sums;
    for (const JobResult& j : jobs) {
      if (!hasDrift(j)) continue;
      for (const auto& kv : j.values)
        if (kv.first == key) {
          const std::string name = j.dataset + " " + j.preset;
          if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
          auto& s = sums[name][kv.second];
          s.first += j.drift.translation_percent;
          s.second += 1;
        }
    }
    for (const auto& name : names) {
      SweepSeries series{name, {}, {}};
      for (std::size_t i = 0; i < values.size(); ++i) {
        const auto it = sums[name].find(values[i]);
        if (it == sums[name].end()) continue;
        series.x.push_back(numeric ? std::strtod(values[i].c_str(), nullptr)
                                   : static_cast<double>(i));
        series.y.push_back(it->second.first / it->second.second);
      }
      figure.series.push_back(series);
    }
    if (!figure.series.empty()) figures.push_back(figure);
  }
  return figures;
}

}  // namespace cfear::study
