#include "cfear/eval/run_results_folder.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "cfear/error.h"
#include "cfear/io/input_file.h"
#include "cfear/io/run_files.h"

namespace fs = std::filesystem;

namespace cfear {

namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Every .txt in a results folder except the fixed names is a <sequence>.txt candidate.
std::vector<fs::path> sequenceFileCandidates(const fs::path& folder) {
  static const std::set<std::string> fixed = {run_files::kTrajectoryKitti,
                                              run_files::kGroundTruthKitti, run_files::kConfig,
                                              run_files::kStatus, run_files::kDrift};
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(folder, ec))
    if (item.path().extension() == ".txt" && !fixed.count(item.path().filename().string()) &&
        isFile(item.path()))
      found.push_back(item.path());
  std::sort(found.begin(), found.end());
  return found;
}

void readStatus(const fs::path& path, RunResultsFolder& run) {
  std::ifstream in = openInputFile(path.string(), "the run's status file", kMaxSettingsFileBytes);
  std::string word, state, of;
  std::size_t done = 0, asked = 0;
  if (!(in >> word >> state) || word != "status" || (state != "complete" && state != "interrupted"))
    throw Error(path.string(), "expected 'status complete' or 'status interrupted' first");
  run.interrupted = state == "interrupted";
  if (!(in >> word >> done >> of >> asked) || word != "scans" || of != "of" || done > asked)
    throw Error(path.string(), "expected 'scans <done> of <asked>' after the status");
  run.scans_done = done;
  run.scans_asked = asked;
}

}  // namespace

bool isRunResultsFolder(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  const fs::path f(folder);
  return isFile(f / run_files::kStatus) || isFile(f / run_files::kConfig);
}

RunResultsFolder readRunResultsFolder(const std::string& folder) {
  if (!isRunResultsFolder(folder))
    throw Error(folder, "not a results folder of cfear_odometry (no status.txt or config.txt)");
  const fs::path f(folder);
  RunResultsFolder run;
  run.folder = folder;
  const auto candidates = sequenceFileCandidates(f);
  if (candidates.size() > 1)
    throw Error(folder, "several files could be the run's <sequence>.txt (" +
                            candidates[0].filename().string() + ", " +
                            candidates[1].filename().string() + ")");
  if (!candidates.empty()) {
    run.sequence_file = candidates[0].string();
    run.sequence_name = candidates[0].stem().string();
  } else {
    fs::path p = fs::absolute(f).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    run.sequence_name = p.filename().string();
  }
  if (isFile(f / run_files::kTrajectoryKitti))
    run.kitti_file = (f / run_files::kTrajectoryKitti).string();
  if (isFile(f / run_files::kTrajectoryTum))
    run.tum_file = (f / run_files::kTrajectoryTum).string();
  if (run.sequence_file.empty() && run.kitti_file.empty() && run.tum_file.empty())
    throw Error(folder,
                "a results folder without a trajectory (no <sequence>.txt, trajectory_kitti.txt "
                "or trajectory.tum)");
  if (isFile(f / run_files::kStatus)) readStatus(f / run_files::kStatus, run);
  return run;
}

std::string runTrajectoryIn(const RunResultsFolder& run, TrajectoryFormat format) {
  const std::string& file = format == TrajectoryFormat::kBoreas ? run.sequence_file
                            : format == TrajectoryFormat::kTum  ? run.tum_file
                                                                : run.kitti_file;
  if (file.empty())
    throw Error(run.folder, "has no trajectory in the " + trajectoryFormatName(format) +
                                " format of the ground truth");
  return file;
}

std::string runTrajectoryForSequence(const RunResultsFolder& run) {
  if (!run.sequence_file.empty()) return run.sequence_file;
  return run.tum_file.empty() ? run.kitti_file : run.tum_file;
}

}  // namespace cfear
