#pragma once
// The result files of one odometry run, as cfear_odometry writes them into its results folder
// (each atomically): trajectory_kitti.txt (KITTI), trajectory.tum (TUM), <name>.txt (the Boreas
// odometry benchmark: one line per radar scan, stamped with the dataset's own file stamps),
// config.txt (the configuration, readable with --config), status.txt ("status complete" or
// "status interrupted", and "scans <processed> of <asked>") and, with ground truth,
// ground_truth_kitti.txt and drift.txt.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/io/run_files.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/pose.h"

namespace cfear {

struct RunResults {
  std::string name;                          // names <name>.txt
  Trajectory estimate;                       // one pose per processed scan
  std::vector<std::int64_t> file_stamps_us;  // each scan's own file stamp (Boreas benchmark)
  std::optional<Trajectory> ground_truth;    // as long as the estimate, if there is one
  OdometryConfig config;
  std::size_t scans_in_input = 0;  // scans asked for (the sequence, or --max-scans)
  bool interrupted = false;        // stopped by a signal before the last of them
};

// The results of a run over the first estimate.size() scans of `sequence`: the estimate, each
// scan's file stamp and, if the sequence has one, the ground truth of the same scans.
RunResults runResultsOf(const std::string& name, const Trajectory& estimate,
                        const ScanSequence& sequence, const OdometryConfig& config,
                        std::size_t scans_in_input);

// Writes the files; returns the drift when there is ground truth.
std::optional<DriftResult> writeRunResults(const std::filesystem::path& folder,
                                           const RunResults& results);

// One line: "drift 0.32 % / 0.09 deg/100m over 565 segments (...)", or why there is none.
std::string driftLine(const std::optional<DriftResult>& drift, const RunResults& results);

}  // namespace cfear
