#pragma once
// Renders the polar scans a spinning FMCW radar would record driving through a World along
// a MotionProfile. Each effect has a physical reason (see radar_simulator.cpp):
// beam width, range spread, speckle, noise floor, range attenuation, occlusion with partial
// penetration, multipath ghosts, azimuth sidelobes, saturation and near-range leakage.
#include <cstdint>
#include <memory>
#include <vector>

#include "cfear/polar_scan.h"
#include "cfear/sim/motion_profile.h"
#include "cfear/sim/sensor_preset.h"
#include "cfear/sim/world.h"

namespace cfear::sim {

class PathIndex;

struct RadarModel {
  int num_azimuths = 400;
  double sweep_s = 0.25;              // 4 Hz
  double beam_width_deg = 1.8;        // two-way -3 dB azimuth beam width of a Navtech
  int rays_per_beam = 5;              // sub-rays across the beam
  double speckle_sigma = 4.0;         // intensity units (about 2 dB) per return
  double noise_zero_fraction = 0.35;  // share of bins the sensor reports as 0
  double noise_mean_near = 15.0;      // mean of the non-zero noise at short range
  double noise_mean_far = 5.5;        // and beyond 100 m
  double range_loss_per_decade = 14;  // units of return loss per tenfold range
  double sidelobe_level = 30;         // units below a strong return, in neighbouring azimuths
  double ghost_probability = 0.15;    // chance a strong return has a double-bounce ghost
  int moving_vehicles = 0;            // vehicles in the other lane (3.2 m right), oncoming
  bool scene_traffic = true;          // the scene's own traffic (World::traffic) drives too
};

class RadarSimulator {
 public:
  RadarSimulator(const World& world, const MotionProfile& profile, const SensorPreset& sensor,
                 const RadarModel& model, std::uint32_t seed);

  // Scan k: its mid-sweep timestamp is start_time_us + k * sweep (the scan timestamp
  // convention), azimuth a is acquired at first + a * sweep / azimuths.
  PolarScan render(std::size_t k) const;
  std::int64_t scanTimestamp_us(std::size_t k) const;
  std::int64_t azimuthTime_us(std::size_t k, int azimuth) const;
  // Exact sensor pose at a time (the profile's pose at the time since scan 0's mid-sweep).
  Se2 poseAt(std::int64_t t_us) const;
  const SensorPreset& sensor() const { return sensor_; }
  const RadarModel& model() const { return model_; }
  // Whether a world point lies on a moving vehicle at t_us, or within margin_m of it (the
  // range response spreads its echo): which of a scan's returns are traffic, for figures and
  // diagnoses.
  bool onVehicle(const Eigen::Vector2d& world_m, std::int64_t t_us, double margin_m) const;

 private:
  struct VehicleBox {
    Eigen::Vector2d centre, half_length, half_width;  // world frame
  };
  VehicleBox vehicleAt(const MovingVehicle& v, std::int64_t t_us) const;
  const World& world_;
  const MotionProfile& profile_;
  SensorPreset sensor_;
  RadarModel model_;
  std::uint32_t seed_;
  std::vector<std::uint16_t> exp_table_;  // Exp(1) samples x 256 for the noise floor
  std::vector<MovingVehicle> vehicles_;
  std::shared_ptr<const PathIndex> path_;
  double path_length_m_;
};

}  // namespace cfear::sim
