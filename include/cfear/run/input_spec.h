#pragma once
// What a run is asked to read: a dataset folder (Oxford, Boreas, MulRan, RADIATE, detected from the
// layout), a ROS bag or a simulated drive, written the way the tools take it on the command line:
//   FOLDER              a dataset folder
//   FILE.bag, FILE.db3  a ROS 1 or ROS 2 bag (or a ROS 2 bag folder), cfear/datasets/bag_sequence.h
//   sim:SCENE[:METRES]  a simulated drive of that scene (default 2000 m)
//   sim-along:FILE[@NAME]  a simulated urban drive along a real route: an Oxford
//                          radar_odometry.csv, a Boreas radar_poses.csv, KITTI poses (one
//                          per 4 Hz radar frame) or a Boreas benchmark file
//                          (cfear/sim/route_profile.h); NAME names its results
// and the stable name its results are filed under.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/sim/simulated_sequence.h"

namespace cfear {

struct InputSpec {
  std::string folder;  // the dataset folder or bag; empty for a simulated drive
  DatasetKind dataset = DatasetKind::kAuto;
  SequenceOptions options;  // also for a bag: ground truth or not, the range resolution
  BagOptions bag;           // a bag's topics and what its images do not say
  std::optional<sim::SimulationParams> simulation;
};

InputSpec folderInput(const std::string& folder, DatasetKind dataset = DatasetKind::kAuto,
                      const SequenceOptions& options = {});
InputSpec simulatedInput(const sim::SimulationParams& params);
// The command-line form above; `seed` seeds a simulated drive. Throws cfear::Error naming the
// spec for a malformed one (an unknown scene, a length that is not a positive number).
InputSpec parseInputSpec(const std::string& text, std::uint32_t seed = 7);
// "FILE" or "FILE@NAME" (sim-along:, the tools' --trajectory) into sim.trajectory_file and
// sim.route_name. The text after the last '@' is the name unless it holds a '/' (then the
// '@' is part of a folder's name); a name is letters, digits, '.', '_', '-'. Throws
// cfear::Error naming `where` for an empty file or a malformed name.
void setSimulationRoute(sim::SimulationParams& sim, const std::string& text,
                        const std::string& where);

// The name results are filed under: a dataset folder's own name (also for paths ending in
// "/" or "/."), a bag file's stem, sim_<scene>_<metres>m, sim_along_<route name> (another scene
// than urban: sim_<scene>_along_<route name>); a seed other than the default 7 adds _seed<N>. The
// route name is the NAME of FILE@NAME, else routeName(FILE).
std::string inputLabel(const InputSpec& spec);
// A route file's name, from its path: the file's stem (2019-01-10-11-46-21_radar_odometry,
// boreas-2020-11-26-13-5801), except for stems that say nothing alone.
//   <D>/job_N/gt/01.txt         -> <D>_job_N     (the seed paper's runs; est/ adds _est,
//   <D>/gt/07.txt               -> <D>_07         another sequence number than 01 adds _<NN>)
//   <sequence>/applanix/radar_poses.csv -> <sequence>
// Oxford's gt/radar_odometry.csv keeps its stem, as before (name it with @NAME).
std::string routeName(const std::string& route_file);

struct OpenedInput {
  std::string label;        // inputLabel
  std::string description;  // "real oxford scans", "simulated highway drive", ...
  std::unique_ptr<ScanSequence> sequence;
};
// Opens the folder (lists its scans, loads its ground truth) or sets up the simulation.
OpenedInput openInput(const InputSpec& spec);

}  // namespace cfear
