#pragma once
// A simulated drive as a ScanSequence: scans are rendered on demand by read(i), so the
// odometry, tests and benchmarks run on kilometres of driving without writing files; the
// ground truth is the exact pose at each scan timestamp.
#include <memory>
#include <string>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/sim/motion_profile.h"
#include "cfear/sim/radar_simulator.h"
#include "cfear/sim/world.h"

namespace cfear::sim {

constexpr double kMaxSimulatedLength_m = 100000.0;  // a generated drive's length

struct SimulationParams {
  Scene scene = Scene::kUrban;
  double length_m = 2000.0;  // generated drive length (ignored with a trajectory)
  std::uint32_t seed = 7;
  std::string sensor = "oxford";  // sensor preset
  // A real route to drive along (optional): any file of cfear/sim/route_profile.h; scan k
  // is taken at the route's pose k.
  std::string trajectory_file;
  std::string route_name;     // names the route in inputLabel; empty: named after its path
  std::size_t max_scans = 0;  // > 0 stops after this many scans
  RadarModel radar;           // radar.scene_traffic: the scene's traffic drives too
  // Scene edits, for diagnoses: the scene without these materials, and a drive that starts
  // skip_s seconds into the generated one (a moving start; the world is the full drive's).
  std::vector<MaterialId> without;
  double skip_s = 0;
};

class SimulatedSequence : public ScanSequence {
 public:
  explicit SimulatedSequence(const SimulationParams& params);
  PolarScan read(std::size_t i) const override;
  const RadarSimulator& simulator() const { return *simulator_; }
  const MotionProfile& profile() const { return profile_; }
  const World& world() const { return world_; }
  const SimulationParams& params() const { return params_; }

 private:
  SimulationParams params_;
  MotionProfile profile_;
  World world_;
  std::unique_ptr<RadarSimulator> simulator_;
};

}  // namespace cfear::sim
