#pragma once
// The radars the simulator imitates, with the facts of their datasets
// (docs/datasets.md) and the on-disk format each is written in.
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"

namespace cfear::sim {

struct SensorPreset {
  std::string name;   // --sensor value
  std::string model;  // PolarScan::sensor
  int num_bins;
  double resolution_m;
  int first_encoder;   // encoder count of azimuth 0 (14 counts per azimuth)
  DatasetKind format;  // the dataset layout this sensor's data comes in
  SpinDirection spin;
  double range_offset_m;       // what the dataset's reader applies
  std::int64_t start_time_us;  // a date the dataset could have (Boreas' resolution depends on it)
};

// "oxford" (CTS350-X), "boreas" (CIR304-H, 0.0596 m, 2021), "boreas-rt" (RAS6), "mulran"
// (CIR204-H); throws cfear::Error for anything else.
const SensorPreset& sensorPreset(const std::string& name);
// The default sensor of a dataset format.
const SensorPreset& defaultSensorFor(DatasetKind format);
std::vector<std::string> sensorPresetNames();

}  // namespace cfear::sim
