#include "cfear/sim/simulated_sequence.h"

#include <algorithm>
#include <cmath>

#include "cfear/error.h"
#include "cfear/sim/route_profile.h"
#include "cfear/sim/sensor_preset.h"

namespace cfear::sim {

SimulatedSequence::SimulatedSequence(const SimulationParams& params)
    : ScanSequence(sensorPreset(params.sensor).format, "simulated:" + sceneName(params.scene)),
      params_(params) {
  const SensorPreset& sensor = sensorPreset(params.sensor);
  if (params.radar.moving_vehicles < 0 || params.radar.moving_vehicles > 10000)
    throw Error("", "moving vehicles must be within [0, 10000]");
  if (params.trajectory_file.empty()) {
    if (!(params.length_m > 0) || !std::isfinite(params.length_m))
      throw Error("", "drive length must be a positive number of metres");
    // 100 km: 4,000 scans at motorway speed and a world of ~0.5 GB; longer would exhaust
    // memory before the first scan.
    if (params.length_m > kMaxSimulatedLength_m)
      throw Error("", "drive length " + std::to_string(params.length_m) +
                          " m is over the simulator's limit of 100000 m");
    profile_ = generateDrive(driveParamsFor(params.scene, params.length_m, params.seed));
  } else {
    profile_ = profileFromRouteFile(params.trajectory_file, params.radar.sweep_s, params.max_scans);
    // The world is built along the whole route: a pose 5e7 m away (or one jump there) filled
    // 4 GB before the first scan. The same limit as a generated drive, and no step between
    // samples faster than 200 m/s.
    if (!(profile_.length_m() <= kMaxSimulatedLength_m))
      throw Error(params.trajectory_file, "the route is " + std::to_string(profile_.length_m()) +
                                              " m long, over the simulator's limit of 100000 m");
    const auto& samples = profile_.samples();
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const double dt = samples[i].t_s - samples[i - 1].t_s;
      const double step_m =
          std::hypot(samples[i].x_m - samples[i - 1].x_m, samples[i].y_m - samples[i - 1].y_m);
      if (!(step_m <= 200.0 * std::max(dt, 1e-3)))
        throw Error(params.trajectory_file, "the route jumps " + std::to_string(step_m) + " m in " +
                                                std::to_string(dt) + " s near " +
                                                std::to_string(samples[i].t_s) +
                                                " s, faster than 200 m/s: not a drive");
    }
  }
  world_ = buildWorld(params.scene, profile_, params.seed);
  if (!params.without.empty()) world_ = withoutMaterials(world_, params.without, true);
  if (!(params.skip_s >= 0) || !std::isfinite(params.skip_s))
    throw Error("", "the seconds skipped at the start must be a non-negative number");
  if (params.skip_s > 0) {
    std::vector<ProfileSample> samples;
    for (const ProfileSample& p : profile_.samples())
      if (p.t_s >= params.skip_s)
        samples.push_back({p.t_s - params.skip_s, p.x_m, p.y_m, p.yaw_rad});
    if (samples.size() < 2)
      throw Error("", "the drive is shorter than the " + std::to_string(params.skip_s) +
                          " s skipped at its start");
    profile_ = MotionProfile(std::move(samples));
  }
  simulator_ =
      std::make_unique<RadarSimulator>(world_, profile_, sensor, params.radar, params.seed);
  // One scan per sweep over the drive (the scan at t = 0 included).
  std::size_t n =
      static_cast<std::size_t>(std::floor(profile_.duration_s() / params.radar.sweep_s + 1e-9)) + 1;
  if (params.max_scans > 0) n = std::min(n, params.max_scans);
  Trajectory gt;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t t = simulator_->scanTimestamp_us(k);
    // Named as the dataset would name the file.
    std::int64_t name_us = t;
    if (sensor.format == DatasetKind::kOxford) name_us = simulator_->azimuthTime_us(k, 0);
    if (sensor.format == DatasetKind::kBoreas)
      name_us = simulator_->azimuthTime_us(k, params.radar.num_azimuths / 2 - 1);
    if (sensor.format == DatasetKind::kMulran)
      name_us = simulator_->azimuthTime_us(k, params.radar.num_azimuths - 1);
    const std::string name = sensor.format == DatasetKind::kMulran ? std::to_string(name_us) + "000"
                                                                   : std::to_string(name_us);
    entries_.push_back({"", name, name_us});
    const Se2 p = simulator_->poseAt(t);
    gt.push_back({t, Se2{p.x_m, p.y_m, p.yaw_rad}.matrix()});
  }
  ground_truth_ = relativeToFirst(gt);
  ground_truth_path_ = "simulator";
}

PolarScan SimulatedSequence::read(std::size_t i) const {
  if (i >= size()) throw Error(folder_, "scan index " + std::to_string(i) + " out of range");
  PolarScan scan = simulator_->render(i);
  scan.name = entries_[i].name;
  return scan;
}

}  // namespace cfear::sim
