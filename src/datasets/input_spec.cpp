#include "cfear/datasets/input_spec.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear {

InputSpec folderInput(const std::string& folder, DatasetKind dataset,
                      const SequenceOptions& options) {
  InputSpec spec;
  spec.folder = folder;
  spec.dataset = dataset;
  spec.options = options;
  return spec;
}

InputSpec simulatedInput(const sim::SimulationParams& params) {
  InputSpec spec;
  spec.simulation = params;
  return spec;
}

InputSpec parseInputSpec(const std::string& text, std::uint32_t seed) {
  sim::SimulationParams sim;
  sim.seed = seed;
  if (text.rfind("sim-along:", 0) == 0) {
    sim.trajectory_csv = text.substr(10);
    if (sim.trajectory_csv.empty()) throw Error(text, "sim-along needs a radar_odometry.csv");
    return simulatedInput(sim);
  }
  if (text.rfind("sim:", 0) == 0) {
    const std::string rest = text.substr(4);
    const auto colon = rest.find(':');
    sim.scene = sim::sceneFromName(rest.substr(0, colon));
    if (colon != std::string::npos) {
      const std::string metres = rest.substr(colon + 1);
      char* end = nullptr;
      sim.length_m = std::strtod(metres.c_str(), &end);
      if (metres.empty() || *end != '\0' || !(sim.length_m > 0) || !std::isfinite(sim.length_m))
        throw Error(text, "the drive length must be a positive number of metres");
    }
    return simulatedInput(sim);
  }
  return folderInput(text);
}

std::string sequenceName(const std::string& folder) {
  fs::path p = fs::absolute(fs::path(folder)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "a/b/" and "a/b/." normalise to "a/b/"
  const std::string name = p.filename().string();
  return name.empty() ? "sequence" : name;
}

std::string inputLabel(const InputSpec& spec) {
  if (!spec.simulation) return sequenceName(spec.folder);
  const sim::SimulationParams& sim = *spec.simulation;
  std::string label;
  if (!sim.trajectory_csv.empty()) {
    const std::string stem = fs::path(sim.trajectory_csv).stem().string();
    label = sim.scene == sim::Scene::kUrban ? "sim_along_" + stem
                                            : "sim_" + sim::sceneName(sim.scene) + "_along_" + stem;
  } else {
    char metres[64];
    std::snprintf(metres, sizeof metres, "_%.0fm", sim.length_m);
    label = "sim_" + sim::sceneName(sim.scene) + metres;
  }
  if (sim.seed != sim::SimulationParams().seed) label += "_seed" + std::to_string(sim.seed);
  return label;
}

OpenedInput openInput(const InputSpec& spec) {
  OpenedInput in;
  in.label = inputLabel(spec);
  if (spec.simulation) {
    const sim::SimulationParams& sim = *spec.simulation;
    in.sequence = std::make_unique<sim::SimulatedSequence>(sim);
    in.description =
        sim.trajectory_csv.empty()
            ? "simulated " + sim::sceneName(sim.scene) + " drive"
            : "simulated drive along " + fs::path(sim.trajectory_csv).filename().string();
  } else {
    in.sequence = openScanSequence(spec.folder, spec.dataset, spec.options);
    in.description = "real " + datasetKindName(in.sequence->kind()) + " scans";
  }
  return in;
}

}  // namespace cfear
