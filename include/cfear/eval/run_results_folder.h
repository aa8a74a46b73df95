#pragma once
// A results folder of cfear_odometry read back for evaluation (run_results.h writes it): which
// trajectory files it holds, the sequence it ran on (the name of its <sequence>.txt, the Boreas
// benchmark file stamped with the scans' own file names) and whether the run finished.
#include <cstddef>
#include <optional>
#include <string>

#include "cfear/io/trajectory_io.h"

namespace cfear {

struct RunResultsFolder {
  std::string folder;
  std::string sequence_name;  // <sequence>.txt's stem, or the folder's name without that file
  std::string sequence_file;  // <sequence>.txt (Boreas format, file stamps); empty if absent
  std::string kitti_file;     // trajectory_kitti.txt; empty if absent
  std::string tum_file;       // trajectory.tum; empty if absent
  // From status.txt, if present: "status interrupted" means stopped before the last scan asked.
  bool interrupted = false;
  std::optional<std::size_t> scans_done, scans_asked;
};

// A folder that cfear_odometry wrote: it has status.txt or config.txt beside a trajectory (or,
// as an error of readRunResultsFolder, without one). Never throws.
bool isRunResultsFolder(const std::string& folder);

// Throws cfear::Error naming the folder if it holds no trajectory, several candidate
// <sequence>.txt files, or a status.txt that is not "status <complete|interrupted>" and
// "scans <done> of <asked>".
RunResultsFolder readRunResultsFolder(const std::string& folder);

// The trajectory to compare with ground truth in `format`: Boreas <sequence>.txt, TUM
// trajectory.tum, KITTI trajectory_kitti.txt. Throws cfear::Error naming the folder if it
// lacks that file.
std::string runTrajectoryIn(const RunResultsFolder& run, TrajectoryFormat format);

// The file to pair with a dataset sequence by scan: <sequence>.txt (exact file stamps), else
// trajectory.tum (by time), else trajectory_kitti.txt (by scan index).
std::string runTrajectoryForSequence(const RunResultsFolder& run);

}  // namespace cfear
