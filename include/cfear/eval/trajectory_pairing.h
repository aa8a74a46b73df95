#pragma once
// Which estimate goes with which ground truth: trajectory files paired by name (gt/01.txt with
// est/01.txt, as radar_kitti_benchmark lays them out) or given as two files, and their poses
// paired by timestamp when both files carry timestamps (nearest within a tenth of the median
// frame interval), by line otherwise.
#include <optional>
#include <string>
#include <vector>

#include "cfear/io/trajectory_io.h"
#include "cfear/pose.h"

namespace cfear {

struct TrajectoryFilePair {
  std::string ground_truth, estimate;
};
// Two folders: every estimate file with its ground-truth file (groundTruthFileFor), sorted by
// name; two files: that pair. Throws cfear::Error naming what is missing.
std::vector<TrajectoryFilePair> findTrajectoryPairs(const std::string& ground_truth,
                                                    const std::string& estimate);

// The file in `ground_truth_folder` for an estimate file named `estimate_name`: one of the same
// name, else the seed authors' name for it, the stem followed by "01" (their published runs
// hold est/boreas/<sequence>.txt beside gt/boreas/<sequence>01.txt). Empty if neither is there.
std::string groundTruthFileFor(const std::string& ground_truth_folder,
                               const std::string& estimate_name);

struct PairedTrajectories {
  Trajectory ground_truth, estimate;  // equally long, pose i with pose i
};
// Reads both files (in `format`, or each in its recognised format) and pairs their poses.
// Throws cfear::Error naming the file for an estimate pose without a ground-truth partner, or
// untimed files of different lengths.
PairedTrajectories readPairedTrajectories(const TrajectoryFilePair& files,
                                          std::optional<TrajectoryFormat> format = {});

// Replaces `ground_truth` by its pose nearest in time to each pose of `estimate` (within a tenth
// of its median frame interval). Throws cfear::Error naming estimate_path for a pose without one.
void pairByTimestamp(Trajectory& ground_truth, const Trajectory& estimate,
                     const std::string& ground_truth_path, const std::string& estimate_path);

}  // namespace cfear
