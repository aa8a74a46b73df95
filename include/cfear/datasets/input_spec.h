#pragma once
// What a run is asked to read: a dataset folder (Oxford, Boreas, MulRan, RADIATE, detected from the
// layout) or a simulated drive, written the way the tools take it on the command line:
//   FOLDER              a dataset folder
//   sim:SCENE[:METRES]  a simulated drive of that scene (default 2000 m)
//   sim-along:CSV       a simulated urban drive along a real Oxford radar_odometry.csv
// and the stable name its results are filed under.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/sim/simulated_sequence.h"

namespace cfear {

struct InputSpec {
  std::string folder;  // the dataset folder; empty for a simulated drive
  DatasetKind dataset = DatasetKind::kAuto;
  SequenceOptions options;
  std::optional<sim::SimulationParams> simulation;
};

InputSpec folderInput(const std::string& folder, DatasetKind dataset = DatasetKind::kAuto,
                      const SequenceOptions& options = {});
InputSpec simulatedInput(const sim::SimulationParams& params);
// The command-line form above; `seed` seeds a simulated drive. Throws cfear::Error naming the
// spec for a malformed one (an unknown scene, a length that is not a positive number).
InputSpec parseInputSpec(const std::string& text, std::uint32_t seed = 7);

// The name results are filed under: a dataset folder's own name (also for paths ending in
// "/" or "/."), sim_<scene>_<metres>m, sim_along_<trajectory file stem> (another scene than
// urban: sim_<scene>_along_<stem>); a seed other than the default 7 adds _seed<N>.
std::string inputLabel(const InputSpec& spec);
// The last meaningful component of a folder path ("a/b/", "a/b/." and "a/b" give "b").
std::string sequenceName(const std::string& folder);

struct OpenedInput {
  std::string label;        // inputLabel
  std::string description;  // "real oxford scans", "simulated highway drive", ...
  std::unique_ptr<ScanSequence> sequence;
};
// Opens the folder (lists its scans, loads its ground truth) or sets up the simulation.
OpenedInput openInput(const InputSpec& spec);

}  // namespace cfear
