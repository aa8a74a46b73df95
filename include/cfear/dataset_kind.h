#pragma once
// Which dataset a sequence comes from. The method's presets depend on it (the sensor's range
// resolution and sweep differ), so it sits below both the configuration and the readers.
#include <string>

namespace cfear {

enum class DatasetKind { kAuto, kOxford, kBoreas, kMulran, kRadiate, kBag };  // kBag: a ROS bag

// "auto", "oxford", "boreas", "mulran", "radiate", "bag"; throws cfear::Error for another name.
DatasetKind datasetKindFromName(const std::string& name);
std::string datasetKindName(DatasetKind kind);

}  // namespace cfear
