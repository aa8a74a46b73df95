#include "cfear/sim/sensor_preset.h"

#include "cfear/datasets/dataset_constants.h"
#include "cfear/error.h"

namespace cfear::sim {

namespace {
const std::vector<SensorPreset>& presets() {
  static const std::vector<SensorPreset> kPresets = {
      {"oxford", "CTS350-X", kOxfordBins, kOxfordResolution_m, 13, DatasetKind::kOxford,
       SpinDirection::kClockwise, 0.0, 1547120000000000LL},
      {"boreas", "CIR304-H", kBoreasCir304Bins, kBoreasOldResolution_m, 7, DatasetKind::kBoreas,
       SpinDirection::kClockwise, kBoreasRangeOffset_m, 1611662400000000LL},
      {"boreas-rt", "RAS6", kBoreasRas6Bins, kBoreasNewResolution_m, 7, DatasetKind::kBoreas,
       SpinDirection::kClockwise, kBoreasRangeOffset_m, 1733239500000000LL},
      // MulRan has no encoder column; its reader takes theta_a = 2 pi (a + 1) / 400,
      // i.e. 14 (a + 1) counts.
      {"mulran", "CIR204-H", kMulranBins, kMulranResolution_m, 14, DatasetKind::kMulran,
       SpinDirection::kCounterClockwise, 0.0, 1564718000000000LL},
  };
  return kPresets;
}
}  // namespace

const SensorPreset& sensorPreset(const std::string& name) {
  for (const auto& p : presets())
    if (p.name == name) return p;
  throw Error("", "unknown sensor '" + name + "' (expected oxford, boreas, boreas-rt or mulran)");
}

const SensorPreset& defaultSensorFor(DatasetKind format) {
  for (const auto& p : presets())
    if (p.format == format) return p;
  throw Error("", "no sensor for dataset format " + datasetKindName(format));
}

std::vector<std::string> sensorPresetNames() {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.push_back(p.name);
  return names;
}

}  // namespace cfear::sim
