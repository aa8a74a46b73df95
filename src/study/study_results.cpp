#include "cfear/study/study_results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "cfear/error.h"
#include "cfear/eval/statistics.h"
#include "cfear/io/input_file.h"
#include "cfear/io/run_files.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/trajectory_io.h"

namespace fs = std::filesystem;

namespace cfear::study {
namespace {

// "key value" lines (job.txt) or "key, value" lines (the authors' pars.txt).
std::multimap<std::string, std::string> keyValues(const fs::path& path, const std::string& split) {
  std::ifstream in = openInputFile(path.string(), "job file", kMaxSettingsFileBytes);
  std::multimap<std::string, std::string> out;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(split);
    if (at == std::string::npos) continue;
    std::string value = line.substr(at + split.size());
    while (!value.empty() && (value.back() == ' ' || value.back() == '\r')) value.pop_back();
    while (!value.empty() && value.front() == ' ') value.erase(0, 1);
    out.emplace(line.substr(0, at), value);
  }
  return out;
}

std::string one(const std::multimap<std::string, std::string>& kv, const std::string& key,
                const fs::path& file) {
  const auto it = kv.find(key);
  if (it == kv.end()) throw Error(file.string(), "no '" + key + "' line");
  return it->second;
}

// A job.txt value that names a folder or file of the report (pyboreas/<setting>/<sequence>.txt)
// or a field of its CSV and Markdown tables: one path component, nothing a table splits at. A
// results folder may come from anywhere; it must not make the report write outside its own.
std::string oneName(const std::multimap<std::string, std::string>& kv, const std::string& key,
                    const fs::path& file) {
  const std::string value = one(kv, key, file);
  bool plain = !value.empty() && value != "." && value != "..";
  for (const unsigned char c : value)
    plain = plain && c >= 0x20 && c != 0x7f && c != '/' && c != '\\' && c != ',' && c != '|' &&
            c != '"';
  if (!plain)
    throw Error(file.string(), "the " + key + " '" + value +
                                   "' must be one folder name (no /, \\, ',', '|', quotes or "
                                   "control characters)");
  return value;
}

void evaluate(JobResult& r, const Trajectory& gt, const Trajectory& est, const std::string& where) {
  if (gt.size() != est.size())
    throw Error(where, std::to_string(est.size()) + " estimated poses but " +
                           std::to_string(gt.size()) + " ground-truth poses");
  r.poses = est.size();
  r.has_ground_truth = true;
  r.path_m = pathLength_m(gt);
  r.drift = kittiDrift(gt, est, 10);
  if (r.dataset == "boreas")  // pyboreas: planar, every 4th frame, 100-800 m
    r.pyboreas = kittiDrift(gt, est, 4, {100, 200, 300, 400, 500, 600, 700, 800}, true);
  r.errors = trajectoryErrors(gt, est);
}

}  // namespace

JobResult readJobFolder(const std::string& folder) {
  const fs::path f(folder);
  const auto job = keyValues(f / "job.txt", " ");
  JobResult r;
  r.dataset = oneName(job, "dataset", f / "job.txt");
  r.sequence = oneName(job, "sequence", f / "job.txt");
  r.setting = oneName(job, "setting", f / "job.txt");
  r.preset = oneName(job, "preset", f / "job.txt");
  for (auto [it, end] = job.equal_range("value"); it != end; ++it) {
    const auto space = it->second.find(' ');
    r.values.emplace_back(it->second.substr(0, space),
                          space == std::string::npos ? "" : it->second.substr(space + 1));
  }
  r.folder = folder;
  const Trajectory est =
      readTrajectory((f / run_files::kTrajectoryKitti).string(), TrajectoryFormat::kKitti);
  r.poses = est.size();
  std::error_code ec;
  if (fs::exists(f / run_files::kGroundTruthKitti, ec))
    evaluate(r,
             readTrajectory((f / run_files::kGroundTruthKitti).string(), TrajectoryFormat::kKitti),
             est, folder);
  std::vector<double> ms;
  for (const ScanReport& s : readScanReports((f / "scans.csv").string())) ms.push_back(s.totalMs());
  if (!ms.empty()) r.median_ms = medianOf(ms);
  r.timing_source = "this machine";
  return r;
}

JobResult readPublishedJob(const std::string& folder) {
  const fs::path f(folder);
  const auto pars = keyValues(f / "pars.txt", ", ");
  JobResult r;
  r.dataset = one(pars, "dataset", f / "pars.txt");
  r.sequence = one(pars, "sequence", f / "pars.txt");
  r.preset = one(pars, "method", f / "pars.txt");
  r.setting = r.preset + " (published)";
  r.folder = folder;
  evaluate(r, readTrajectory((f / "gt" / "01.txt").string(), TrajectoryFormat::kKitti),
           readTrajectory((f / "est" / "01.txt").string(), TrajectoryFormat::kKitti), folder);
  const auto ms = pars.find("full-est avg");
  if (ms != pars.end()) {
    r.median_ms = std::strtod(ms->second.c_str(), nullptr);
    r.timing_source = "authors' machine (full-est avg)";
  }
  return r;
}

std::vector<JobResult> readStudyResults(const StudyPlan& plan, std::vector<std::string>& missing) {
  std::vector<JobResult> out;
  for (std::size_t q = 0; q < plan.sequences.size(); ++q)
    for (std::size_t k = 0; k < plan.settings.size(); ++k) {
      if (jobState(plan, q, k) != JobState::kComplete) {
        missing.push_back(plan.jobFolder(q, k).string());
        continue;
      }
      out.push_back(readJobFolder(plan.jobFolder(q, k).string()));
    }
  return out;
}

std::vector<JobResult> readResultsFolder(const std::string& folder,
                                         std::vector<std::string>& missing) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder, "no such results folder");
  std::vector<fs::path> ours, published;
  const std::function<void(const fs::path&, int)> walk = [&](const fs::path& dir, int depth) {
    if (fs::exists(dir / "job.txt", ec)) {
      ours.push_back(dir);
      return;
    }
    if (fs::exists(dir / "pars.txt", ec) && fs::exists(dir / "est" / "01.txt", ec)) {
      published.push_back(dir);
      return;
    }
    if (depth == 0) return;
    for (const auto& item : fs::directory_iterator(dir, ec))
      if (item.is_directory() &&
          item.path().filename().string().find(".partial.") == std::string::npos)
        walk(item.path(), depth - 1);
  };
  walk(folder, 3);  // <study>/jobs/<sequence>/<setting>, <root>/<dataset run>/job_N
  std::sort(ours.begin(), ours.end());
  std::sort(published.begin(), published.end(), [](const fs::path& a, const fs::path& b) {
    // job_2 before job_10, as the authors number them
    const auto number = [](const fs::path& p) {
      const std::string name = p.filename().string();
      const auto digit = name.find_first_of("0123456789");
      return digit == std::string::npos ? 0L : std::strtol(name.c_str() + digit, nullptr, 10);
    };
    return a.parent_path() != b.parent_path() ? a.parent_path() < b.parent_path()
                                              : number(a) < number(b);
  });
  std::vector<JobResult> out;
  for (const auto& dir : ours) {
    std::ifstream status(dir / run_files::kStatus);
    std::string first;
    std::getline(status, first);
    if (first != "status complete") {
      missing.push_back(dir.string());
      continue;
    }
    out.push_back(readJobFolder(dir.string()));
  }
  for (const auto& dir : published) out.push_back(readPublishedJob(dir.string()));
  if (out.empty() && missing.empty())
    throw Error(folder, "holds no job folder (job.txt) and no published run (job_N/pars.txt)");
  return out;
}

}  // namespace cfear::study
