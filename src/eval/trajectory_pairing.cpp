#include "cfear/eval/trajectory_pairing.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <tuple>

#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear {

std::string groundTruthFileFor(const std::string& ground_truth_folder,
                               const std::string& estimate_name) {
  const fs::path name(estimate_name);
  std::error_code ec;
  for (const fs::path& candidate :
       {fs::path(ground_truth_folder) / name,
        fs::path(ground_truth_folder) / (name.stem().string() + "01" + name.extension().string())})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  return "";
}

std::vector<TrajectoryFilePair> findTrajectoryPairs(const std::string& ground_truth,
                                                    const std::string& estimate) {
  std::vector<TrajectoryFilePair> pairs;
  std::error_code ec;
  if (fs::is_directory(estimate, ec)) {
    if (!fs::is_directory(ground_truth, ec))
      throw Error(ground_truth, "--est is a folder, so --gt must be one too");
    for (const auto& f : fs::directory_iterator(estimate)) {
      if (!f.is_regular_file()) continue;
      const std::string gt = groundTruthFileFor(ground_truth, f.path().filename().string());
      if (!gt.empty()) pairs.push_back({gt, f.path().string()});
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
      return std::tie(a.ground_truth, a.estimate) < std::tie(b.ground_truth, b.estimate);
    });
    if (pairs.empty())
      throw Error(estimate, "no file with the same name as one in " + ground_truth +
                                " (nor, as the seed authors name ground truth, <name>01.txt)");
    return pairs;
  }
  if (!fs::exists(estimate, ec)) throw Error(estimate, "trajectory file not found");
  if (!fs::exists(ground_truth, ec)) throw Error(ground_truth, "ground-truth file not found");
  return {{ground_truth, estimate}};
}

void pairByTimestamp(Trajectory& gt, const Trajectory& est, const std::string& gt_path,
                     const std::string& est_path) {
  std::vector<std::int64_t> gaps;
  for (std::size_t i = 1; i < gt.size(); ++i)
    gaps.push_back(gt[i].timestamp_us - gt[i - 1].timestamp_us);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const std::int64_t tolerance = gaps.empty() ? 0 : gaps[gaps.size() / 2] / 10;
  Trajectory paired_gt;
  for (const auto& e : est) {
    const auto it =
        std::lower_bound(gt.begin(), gt.end(), e.timestamp_us,
                         [](const StampedPose& p, std::int64_t t) { return p.timestamp_us < t; });
    const StampedPose* best = nullptr;
    for (auto c : {it, it == gt.begin() ? it : it - 1})
      if (c != gt.end() && (!best || std::llabs(c->timestamp_us - e.timestamp_us) <
                                         std::llabs(best->timestamp_us - e.timestamp_us)))
        best = &*c;
    if (!best || std::llabs(best->timestamp_us - e.timestamp_us) > tolerance)
      throw Error(est_path, "pose at " + std::to_string(e.timestamp_us) +
                                " us has no ground-truth pose within " + std::to_string(tolerance) +
                                " us in " + gt_path);
    paired_gt.push_back(*best);
  }
  gt = std::move(paired_gt);
}

PairedTrajectories readPairedTrajectories(const TrajectoryFilePair& files,
                                          std::optional<TrajectoryFormat> format) {
  const TrajectoryFormat gt_format = format ? *format : detectTrajectoryFormat(files.ground_truth);
  const TrajectoryFormat est_format = format ? *format : detectTrajectoryFormat(files.estimate);
  PairedTrajectories p{readTrajectory(files.ground_truth, gt_format),
                       readTrajectory(files.estimate, est_format)};
  const bool timed =
      gt_format != TrajectoryFormat::kKitti && est_format != TrajectoryFormat::kKitti;
  if (timed) {
    pairByTimestamp(p.ground_truth, p.estimate, files.ground_truth, files.estimate);
  } else if (p.ground_truth.size() != p.estimate.size()) {
    throw Error(files.estimate, std::to_string(p.estimate.size()) + " poses but the ground truth " +
                                    files.ground_truth + " has " +
                                    std::to_string(p.ground_truth.size()) +
                                    " (and no timestamps to pair them)");
  }
  return p;
}

}  // namespace cfear
