#pragma once
// The fixed file names of a results folder (the Boreas benchmark file is named after the
// sequence), shared by the writer (cfear/run/run_results.h), the evaluation, which reads results
// folders back, and the tools that list or render them.
namespace cfear::run_files {

inline constexpr const char* kTrajectoryKitti = "trajectory_kitti.txt";
inline constexpr const char* kTrajectoryTum = "trajectory.tum";
inline constexpr const char* kGroundTruthKitti = "ground_truth_kitti.txt";
inline constexpr const char* kGroundTruthTum = "ground_truth.tum";  // cfear_convert's PCD folders
inline constexpr const char* kConfig = "config.txt";
inline constexpr const char* kStatus = "status.txt";
inline constexpr const char* kDrift = "drift.txt";

}  // namespace cfear::run_files
