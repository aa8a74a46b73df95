#pragma once
// The ground truth of a dataset sequence folder in its own layout, one pose per scan with the
// scan's file stamp, so that an estimate can be paired with it scan by scan (the readers of
// scan_sequence.h list the scans and load the ground truth; no scan is decoded):
//   Oxford : gt/radar_odometry.csv + radar.timestamps + radar/<us>.png
//   Boreas : applanix/radar_poses.csv + radar/<us>.png
//   MulRan : global_pose.csv + sensor_data/radar/polar/<ns>.png (or <ns>.csv ray files)
// A dataset root is a folder of such sequence folders (a Boreas root of boreas-* folders).
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/pose.h"

namespace cfear {

struct SequenceGroundTruth {
  std::string folder;  // the sequence folder
  std::string name;    // its own name, as cfear_odometry files its results under
  std::string source;  // the ground-truth file read
  std::vector<std::int64_t> file_stamps_us;  // scan i's file stamp (Boreas benchmark stamps)
  Trajectory poses;                          // scan i's pose, T_first_scan
};

// True if the folder has one of the layouts above (ground truth or not). Never throws.
bool isDatasetSequenceFolder(const std::string& folder);

// The sequence folders directly inside `root`, sorted by name; empty if there are none.
std::vector<std::string> datasetSequenceFolders(const std::string& root);

// Throws cfear::Error naming the folder if it has no ground truth, or the reader's error.
SequenceGroundTruth readSequenceGroundTruth(const std::string& folder);

}  // namespace cfear
