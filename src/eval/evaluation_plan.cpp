#include "cfear/eval/evaluation_plan.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "cfear/error.h"
#include "cfear/eval/run_results_folder.h"
#include "cfear/eval/sequence_ground_truth.h"
#include "cfear/eval/sequence_pairing.h"

namespace fs = std::filesystem;

namespace cfear {

namespace {

enum class Layout { kFile, kSequence, kDatasetRoot, kRun, kRuns, kTrajectoryFolder };

bool isFile(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<std::string> runFoldersIn(const std::string& folder) {
  std::vector<std::string> runs;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(folder, ec))
    if (item.path().filename().string()[0] != '.' && isRunResultsFolder(item.path().string()))
      runs.push_back(item.path().string());
  std::sort(runs.begin(), runs.end());
  return runs;
}

Layout groundTruthLayout(const std::string& path) {
  if (isFile(path)) return Layout::kFile;
  if (isDatasetSequenceFolder(path)) return Layout::kSequence;
  if (!datasetSequenceFolders(path).empty()) return Layout::kDatasetRoot;
  return Layout::kTrajectoryFolder;
}

Layout estimateLayout(const std::string& path) {
  if (isFile(path)) return Layout::kFile;
  if (isRunResultsFolder(path)) return Layout::kRun;
  if (!runFoldersIn(path).empty()) return Layout::kRuns;
  return Layout::kTrajectoryFolder;
}

std::string statusNote(const RunResultsFolder& run) {
  if (!run.interrupted) return "";
  return "interrupted after " + std::to_string(*run.scans_done) + " of " +
         std::to_string(*run.scans_asked) + " scans (status.txt)";
}

// The dataset sequences --gt names, by name.
std::map<std::string, std::string> sequencesOf(const std::string& gt, Layout layout) {
  std::map<std::string, std::string> sequences;
  const auto folders =
      layout == Layout::kSequence ? std::vector<std::string>{gt} : datasetSequenceFolders(gt);
  for (const auto& folder : folders) {
    fs::path p = fs::absolute(folder).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    sequences[p.filename().string()] = folder;
  }
  return sequences;
}

// An estimate named `name` (found at `where`) with its dataset sequence, or one clear error.
EvaluationJob withSequence(const std::map<std::string, std::string>& sequences,
                           const std::string& gt, const std::string& name, const std::string& where,
                           bool single_sequence) {
  auto it = sequences.find(name);
  if (it == sequences.end()) it = sequences.find(name.substr(0, name.find('_')));  // pyboreas
  if (it == sequences.end() && single_sequence) it = sequences.begin();  // the user paired them
  if (it == sequences.end()) {
    std::string known;
    for (const auto& [n, folder] : sequences) known += (known.empty() ? "" : ", ") + n;
    throw Error(where,
                "sequence '" + name + "' is not in --gt " + gt + " (which holds " + known + ")");
  }
  return {it->first, it->second, true, "", ""};
}

[[noreturn]] void unknownGroundTruth(const std::string& gt) {
  throw Error(gt,
              "not a dataset sequence folder (Oxford gt/radar_odometry.csv + radar.timestamps, "
              "Boreas applanix/radar_poses.csv + radar/, MulRan global_pose.csv + polar scans) "
              "nor a root of such folders, which a results folder in --est needs");
}

std::vector<EvaluationJob> againstDataset(const std::string& gt, Layout gt_layout,
                                          const std::string& est, Layout est_layout,
                                          std::optional<TrajectoryFormat> format) {
  const auto sequences = sequencesOf(gt, gt_layout);
  const bool single = gt_layout == Layout::kSequence;
  std::vector<EvaluationJob> jobs;
  const auto addRun = [&](const std::string& folder) {
    const RunResultsFolder run = readRunResultsFolder(folder);
    EvaluationJob job = withSequence(sequences, gt, run.sequence_name, folder, single);
    job.estimate = format ? runTrajectoryIn(run, *format) : runTrajectoryForSequence(run);
    job.run_note = statusNote(run);
    jobs.push_back(job);
  };
  switch (est_layout) {
    case Layout::kFile: {
      EvaluationJob job = withSequence(sequences, gt, fs::path(est).stem().string(), est, single);
      job.estimate = est;
      jobs.push_back(job);
      break;
    }
    case Layout::kRun:
      addRun(est);
      break;
    case Layout::kRuns: {
      std::vector<std::string> runs = runFoldersIn(est);
      if (single) {  // the one results folder of that sequence
        const auto mine = std::find_if(runs.begin(), runs.end(), [&](const std::string& f) {
          return readRunResultsFolder(f).sequence_name == sequences.begin()->first;
        });
        if (mine == runs.end())
          throw Error(est, "no results folder of sequence '" + sequences.begin()->first + "'");
        runs = {*mine};
      }
      for (const auto& folder : runs) addRun(folder);
      break;
    }
    default: {  // pyboreas predictions: <sequence>.txt each
      std::error_code ec;
      std::vector<std::string> files;
      for (const auto& item : fs::directory_iterator(est, ec))
        if (item.path().extension() == ".txt" && isFile(item.path().string()))
          files.push_back(item.path().string());
      std::sort(files.begin(), files.end());
      if (single) {
        const std::string name = sequences.begin()->first;
        const auto mine = std::find_if(files.begin(), files.end(), [&](const std::string& f) {
          const std::string stem = fs::path(f).stem().string();
          return stem == name || stem.substr(0, stem.find('_')) == name;
        });
        if (mine == files.end()) throw Error(est, "no " + name + ".txt in the folder");
        files = {*mine};
      }
      if (files.empty()) throw Error(est, "no <sequence>.txt trajectory in the folder");
      for (const auto& f : files) {
        EvaluationJob job = withSequence(sequences, gt, fs::path(f).stem().string(), f, single);
        job.estimate = f;
        jobs.push_back(job);
      }
    }
  }
  std::sort(jobs.begin(), jobs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (std::size_t i = 1; i < jobs.size(); ++i)
    if (jobs[i].name == jobs[i - 1].name)
      throw Error(jobs[i].estimate, "a second estimate of sequence '" + jobs[i].name +
                                        "' (the first is " + jobs[i - 1].estimate + ")");
  return jobs;
}

}  // namespace

std::vector<EvaluationJob> planEvaluation(const std::string& gt, const std::string& est,
                                          std::optional<TrajectoryFormat> format) {
  std::error_code ec;
  if (!fs::exists(est, ec)) throw Error(est, "trajectory file not found");
  if (!fs::exists(gt, ec)) throw Error(gt, "ground-truth file not found");
  const Layout gt_layout = groundTruthLayout(gt);
  const Layout est_layout = estimateLayout(est);
  if (gt_layout == Layout::kSequence || gt_layout == Layout::kDatasetRoot)
    return againstDataset(gt, gt_layout, est, est_layout, format);
  if (est_layout == Layout::kRun && gt_layout == Layout::kFile) {
    const RunResultsFolder run = readRunResultsFolder(est);
    const TrajectoryFormat gt_format = format ? *format : detectTrajectoryFormat(gt);
    return {{run.sequence_name, gt, false, runTrajectoryIn(run, gt_format), statusNote(run)}};
  }
  if (est_layout == Layout::kRun && gt_layout == Layout::kTrajectoryFolder) {
    // A folder of ground-truth files, such as the seed authors' gt/boreas/: the run's own.
    const RunResultsFolder run = readRunResultsFolder(est);
    const std::string file = groundTruthFileFor(gt, run.sequence_name + ".txt");
    if (!file.empty()) {
      const TrajectoryFormat gt_format = format ? *format : detectTrajectoryFormat(file);
      return {{run.sequence_name, file, false, runTrajectoryIn(run, gt_format), statusNote(run)}};
    }
  }
  if (est_layout == Layout::kRun || est_layout == Layout::kRuns) {
    if (gt_layout == Layout::kFile)
      throw Error(gt, "--est is a folder of results folders, so --gt must be a dataset root");
    unknownGroundTruth(gt);
  }
  std::vector<EvaluationJob> jobs;  // trajectory files, paired by file name
  for (const auto& files : findTrajectoryPairs(gt, est))
    jobs.push_back(
        {fs::path(files.estimate).stem().string(), files.ground_truth, false, files.estimate, ""});
  return jobs;
}

EvaluationPair loadEvaluationPair(const EvaluationJob& job,
                                  std::optional<TrajectoryFormat> format) {
  EvaluationPair pair;
  std::vector<std::string> partial;
  if (!job.run_note.empty()) partial.push_back(job.run_note);
  if (job.ground_truth_is_sequence) {
    const SequenceGroundTruth gt = readSequenceGroundTruth(job.ground_truth);
    pair.poses = pairWithSequence(gt, job.estimate, format);
    if (pair.poses.estimate.size() < gt.poses.size())
      partial.push_back(std::to_string(pair.poses.estimate.size()) + " of the sequence's " +
                        std::to_string(gt.poses.size()) + " scans");
  } else {
    pair.poses = readPairedTrajectories({job.ground_truth, job.estimate}, format);
  }
  for (const auto& p : partial) pair.partial += (pair.partial.empty() ? "" : "; ") + p;
  return pair;
}

}  // namespace cfear
