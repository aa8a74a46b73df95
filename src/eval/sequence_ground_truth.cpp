#include "cfear/eval/sequence_ground_truth.h"

#include <algorithm>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear {

bool isDatasetSequenceFolder(const std::string& folder) {
  try {
    detectDatasetKind(folder);
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::vector<std::string> datasetSequenceFolders(const std::string& root) {
  std::vector<std::string> folders;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(root, ec))
    if (item.is_directory(ec) && item.path().filename().string()[0] != '.' &&
        isDatasetSequenceFolder(item.path().string()))
      folders.push_back(item.path().string());
  std::sort(folders.begin(), folders.end());
  return folders;
}

SequenceGroundTruth readSequenceGroundTruth(const std::string& folder) {
  const auto sequence = openScanSequence(folder);
  if (!sequence->groundTruth())
    throw Error(folder, "the " + datasetKindName(sequence->kind()) +
                            " sequence has no ground truth (Oxford gt/radar_odometry.csv, "
                            "Boreas applanix/radar_poses.csv, MulRan global_pose.csv)");
  SequenceGroundTruth gt;
  gt.folder = folder;
  gt.name = sequenceName(folder);
  gt.source = sequence->groundTruthPath();
  gt.poses = *sequence->groundTruth();
  for (std::size_t i = 0; i < sequence->size(); ++i)
    gt.file_stamps_us.push_back(sequence->entry(i).name_stamp_us);
  return gt;
}

}  // namespace cfear
