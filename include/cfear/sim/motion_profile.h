#pragma once
// The simulated vehicle's motion: planar poses sampled densely in time, interpolated
// linearly in (x, y) and yaw between samples. The simulator renders each azimuth at the pose
// this profile gives for the azimuth's time, and the ground truth is read from the same
// function, so the ground truth is exact by construction.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/angles.h"
#include "cfear/pose.h"

namespace cfear::sim {

struct ProfileSample {
  double t_s;                // seconds since the start of the drive
  double x_m, y_m, yaw_rad;  // yaw unwrapped (continuous), so interpolation never jumps
};

class MotionProfile {
 public:
  MotionProfile() = default;
  explicit MotionProfile(std::vector<ProfileSample> samples);  // t must increase
  Se2 at(double t_s) const;                                    // clamped to the profile's span
  double duration_s() const { return samples_.empty() ? 0.0 : samples_.back().t_s; }
  double length_m() const;
  const std::vector<ProfileSample>& samples() const { return samples_; }

 private:
  std::vector<ProfileSample> samples_;
};

struct DriveParams {
  double length_m = 2000.0;
  double max_speed_mps = 15.0;
  std::uint32_t seed = 1;
  bool straight = false;  // a straight drive (the corridor scene's tunnel)
  // The shape of the drive; the defaults are a city's (the motorway's: driveParamsFor).
  double min_cruise_fraction = 0.5;  // straights are driven at this to 1 x max_speed
  double min_turn_radius_m = 8, turn_radius_span_m = 52;               // more sharp than wide
  double min_turn_angle_rad = kPi / 6, turn_angle_span_rad = kPi / 3;  // heading change
  double min_straight_m = 60, straight_span_m = 240;
  bool stops = true;  // a tenth of the segments are stops of 2-8 s
};

// A generated drive: straights, turns of different sharpness (radius 8-60 m), stops of a few
// seconds, speeds up to max_speed with bounded acceleration, sampled every 10 ms.
MotionProfile generateDrive(const DriveParams& params);

// A real motion profile from Oxford's radar_odometry.csv: the chained poses, one per scan,
// placed at t = k * scan_period_s so that simulated scan k is taken at real pose k exactly
// (the real radar's 4 Hz is replayed at the simulator's sweep rate). `max_scans` > 0 cuts it.
MotionProfile profileFromOxfordOdometry(const std::string& csv_path, double scan_period_s,
                                        std::size_t max_scans = 0);

// A motion profile through the given poses (one per real frame, in order): pose k, projected
// to the plane (x, y, yaw), at t = k * frame_period_s, its yaw unwrapped. Other real routes
// (KITTI, Boreas) are read in cfear/sim/route_profile.h.
MotionProfile profileFromPoses(const Trajectory& poses, double frame_period_s);

}  // namespace cfear::sim
