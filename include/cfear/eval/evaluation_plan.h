#pragma once
// What cfear_eval compares, from its two arguments as the user has them on disk.
//   --gt: a trajectory file; a folder of them (paired by file name, gt/01.txt with est/01.txt,
//         or the seed authors' gt/<sequence>01.txt with <sequence>.txt: groundTruthFileFor);
//         a dataset sequence folder in its own layout (sequence_ground_truth.h); or a dataset
//         root holding several.
//   --est: a trajectory file; a folder of them (or pyboreas predictions, <sequence>.txt each);
//          a results folder of cfear_odometry; or a folder of results folders.
// Against a dataset, estimates are paired with its sequences by name: the results folder's
// <sequence>.txt, a predictions file's stem, or that stem before its first '_' as pyboreas
// reads 'boreas-2021-10-15-12-35_kstrongest_3.txt'.
#include <optional>
#include <string>
#include <vector>

#include "cfear/eval/trajectory_pairing.h"

namespace cfear {

struct EvaluationJob {
  std::string name;          // the row: the sequence's name, or the estimate file's stem
  std::string ground_truth;  // a trajectory file, or a dataset sequence folder
  bool ground_truth_is_sequence = false;
  std::string estimate;  // a trajectory file
  std::string run_note;  // from a results folder's status.txt: "interrupted after 5 of 9 scans"
};

// Sorted by name. Throws cfear::Error naming the path for a missing file, a layout it does not
// know, a results folder without a trajectory, or an estimate whose sequence is not in --gt.
std::vector<EvaluationJob> planEvaluation(const std::string& ground_truth,
                                          const std::string& estimate,
                                          std::optional<TrajectoryFormat> format = {});

struct EvaluationPair {
  PairedTrajectories poses;
  std::string partial;  // why the row covers less than its sequence (empty: all of it)
};
// `format` is the estimate's (and a ground-truth file's); a dataset has its own.
EvaluationPair loadEvaluationPair(const EvaluationJob& job,
                                  std::optional<TrajectoryFormat> format = {});

}  // namespace cfear
