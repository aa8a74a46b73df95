#include "cfear/run/run_results.h"

#include <cstdio>
#include <ostream>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/odometry/config_text.h"

namespace cfear {

RunResults runResultsOf(const std::string& name, const Trajectory& estimate,
                        const ScanSequence& sequence, const OdometryConfig& config,
                        std::size_t scans_in_input) {
  RunResults r;
  r.name = name;
  r.estimate = estimate;
  for (std::size_t i = 0; i < estimate.size(); ++i)
    r.file_stamps_us.push_back(sequence.entry(i).name_stamp_us);
  if (sequence.groundTruth())
    r.ground_truth =
        Trajectory(sequence.groundTruth()->begin(),
                   sequence.groundTruth()->begin() + static_cast<std::ptrdiff_t>(estimate.size()));
  r.config = config;
  r.scans_in_input = scans_in_input;
  return r;
}

std::optional<DriftResult> writeRunResults(const std::filesystem::path& folder,
                                           const RunResults& r) {
  if (r.file_stamps_us.size() != r.estimate.size())
    throw Error(folder.string(), "one file stamp per pose is needed for the Boreas format");
  writeTrajectory((folder / run_files::kTrajectoryKitti).string(), r.estimate,
                  TrajectoryFormat::kKitti);
  writeTrajectory((folder / run_files::kTrajectoryTum).string(), r.estimate,
                  TrajectoryFormat::kTum);
  Trajectory boreas = r.estimate;  // the Boreas benchmark names scans by their file stamps
  for (std::size_t i = 0; i < boreas.size(); ++i) boreas[i].timestamp_us = r.file_stamps_us[i];
  writeTrajectory((folder / (r.name + ".txt")).string(), boreas, TrajectoryFormat::kBoreas);
  writeTextFileAtomically((folder / run_files::kConfig).string(), [&](std::ostream& o) {
    o << "# cfear_odometry configuration (read back with --config)\n" << configToText(r.config);
  });
  writeTextFileAtomically((folder / run_files::kStatus).string(), [&](std::ostream& o) {
    const bool complete = !r.interrupted && r.estimate.size() == r.scans_in_input;
    o << "status " << (complete ? "complete" : "interrupted") << "\nscans " << r.estimate.size()
      << " of " << r.scans_in_input << "\n";
  });
  if (!r.ground_truth) return std::nullopt;
  writeTrajectory((folder / run_files::kGroundTruthKitti).string(), *r.ground_truth,
                  TrajectoryFormat::kKitti);
  const DriftResult drift = kittiDrift(*r.ground_truth, r.estimate);
  writeTextFileAtomically((folder / run_files::kDrift).string(), [&](std::ostream& o) {
    if (drift.segments.empty())  // a path shorter than 100 m: no drift, never 0
      o << "translation_percent n/a\nrotation_deg_per_100m n/a\nsegments 0\n";
    else
      o << "translation_percent " << drift.translation_percent << "\nrotation_deg_per_100m "
        << drift.rotation_deg_per_100m << "\nsegments " << drift.segments.size() << "\n";
  });
  return drift;
}

std::string driftLine(const std::optional<DriftResult>& drift, const RunResults& r) {
  if (!drift) return "no ground truth";
  char text[256];
  if (drift->segments.empty())
    std::snprintf(text, sizeof text,
                  "no drift: the ground-truth path (%.1f m) is shorter than 100 m",
                  pathLength_m(*r.ground_truth));
  else
    std::snprintf(text, sizeof text,
                  "drift %.2f %% / %.2f deg/100m over %zu segments (KITTI, 100-800 m, every 10th "
                  "frame)",
                  drift->translation_percent, drift->rotation_deg_per_100m, drift->segments.size());
  return text;
}

}  // namespace cfear
