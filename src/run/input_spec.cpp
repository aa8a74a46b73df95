#include "cfear/run/input_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear {

InputSpec folderInput(const std::string& folder, DatasetKind dataset,
                      const SequenceOptions& options) {
  if (folder.empty()) throw Error("", "no dataset folder given (an empty path)");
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

namespace {

bool isRouteNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
}

bool allDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

}  // namespace

void setSimulationRoute(sim::SimulationParams& sim, const std::string& text,
                        const std::string& where) {
  sim.trajectory_file = text;
  sim.route_name.clear();
  const auto at = text.rfind('@');
  // A '/' after the last '@' makes it part of a folder name, not a route name.
  if (at != std::string::npos && text.find('/', at) == std::string::npos) {
    sim.trajectory_file = text.substr(0, at);
    sim.route_name = text.substr(at + 1);
    if (sim.route_name.empty() || sim.route_name == "." || sim.route_name == ".." ||
        !std::all_of(sim.route_name.begin(), sim.route_name.end(), isRouteNameChar))
      throw Error(where, "the route name after '@' must be letters, digits, '.', '_' or '-'");
  }
  if (sim.trajectory_file.empty())
    throw Error(where, "a simulated drive along a route needs the route file");
}

std::string routeName(const std::string& route_file) {
  const fs::path path = fs::absolute(fs::path(route_file)).lexically_normal();
  const std::string stem = path.stem().string();
  const fs::path folder = path.parent_path();
  if (allDigits(stem)) {  // a KITTI sequence number, meaningless alone
    fs::path run = folder;
    const std::string role = run.filename().string();
    if (role == "gt" || role == "est") run = run.parent_path();
    std::string name = run.filename().string();
    if (name.empty()) return stem;
    if (name.rfind("job", 0) == 0 && !run.parent_path().filename().empty())
      name = run.parent_path().filename().string() + "_" + name;
    if (role == "est") name += "_est";
    if (stem != "01") name += "_" + stem;  // 01 is the runs' only sequence
    return name;
  }
  if (stem == "radar_poses" && folder.filename() == "applanix" &&
      !folder.parent_path().filename().empty())
    return folder.parent_path().filename().string();  // <sequence>/applanix/radar_poses.csv
  return stem;
}

InputSpec parseInputSpec(const std::string& text, std::uint32_t seed) {
  sim::SimulationParams sim;
  sim.seed = seed;
  if (text.rfind("sim-along:", 0) == 0) {
    setSimulationRoute(sim, text.substr(10), text);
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

std::string inputLabel(const InputSpec& spec) {
  if (!spec.simulation) {
    const fs::path path(spec.folder);
    if (isBagPath(spec.folder) && !fs::is_directory(path)) return path.stem().string();
    return sequenceName(spec.folder);
  }
  const sim::SimulationParams& sim = *spec.simulation;
  std::string label;
  if (!sim.trajectory_file.empty()) {
    const std::string name =
        sim.route_name.empty() ? routeName(sim.trajectory_file) : sim.route_name;
    label = sim.scene == sim::Scene::kUrban ? "sim_along_" + name
                                            : "sim_" + sim::sceneName(sim.scene) + "_along_" + name;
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
    if (sim.trajectory_file.empty()) {
      in.description = "simulated " + sim::sceneName(sim.scene) + " drive";
    } else {
      const fs::path file(sim.trajectory_file);
      const std::string name = sim.route_name.empty() ? routeName(file.string()) : sim.route_name;
      in.description = "simulated drive along " + file.filename().string();
      if (name != file.stem().string()) in.description += " (" + name + ")";
    }
  } else if (isBagPath(spec.folder)) {
    BagOptions bag = spec.bag;
    bag.sensor = spec.dataset;  // a dataset named for a bag: whose radar recorded it
    bag.load_ground_truth = spec.options.load_ground_truth;
    bag.range_resolution_m = spec.options.range_resolution_m;
    in.sequence = openBag(spec.folder, bag);
    in.description = "ROS bag scans on " + bag.scan_topic;
  } else {
    in.sequence = openScanSequence(spec.folder, spec.dataset, spec.options);
    in.description = "real " + datasetKindName(in.sequence->kind()) + " scans";
  }
  return in;
}

}  // namespace cfear
