#pragma once
// A small synthetic radar sequence for the demo until the full simulator lands: a vehicle
// driving at 10 m/s through a street of walls and poles, scanned by an Oxford-like radar
// (400 azimuths, 3768 bins of 0.0438 m, 4 Hz, motion during the sweep), written in the
// Oxford on-disk layout with exact ground truth. Deterministic for a seed.
#include <cstdint>
#include <string>

namespace cfear {

struct SyntheticSequenceParams {
  int num_scans = 20;
  double speed_mps = 10.0;
  double yaw_rate_radps = 0.05;
  std::uint32_t seed = 1;
};

// Writes radar/<us>.png, radar.timestamps and gt/radar_odometry.csv into `folder` (created).
void writeSyntheticOxfordSequence(const std::string& folder, const SyntheticSequenceParams& params);

}  // namespace cfear
