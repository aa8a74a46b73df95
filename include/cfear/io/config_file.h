#pragma once
// How a run's configuration is put together: the preset for the dataset, then a file of
// "key = value" lines (cfear/odometry/config_text.h), then single overrides ("key=value,
// key=value", the tools' --set), each layer changing only the keys it names.
#include <string>
#include <vector>

#include "cfear/dataset_kind.h"
#include "cfear/odometry/odometry_config.h"

namespace cfear {

struct ConfigSources {
  std::string preset = "cfear-ctf-s10";
  DatasetKind dataset = DatasetKind::kOxford;
  std::string config_file;  // "key = value" lines; empty: none
  std::string overrides;    // "key=value[,key=value]"; empty: none
};
// preset -> file -> overrides, then validateConfig. Throws cfear::Error naming the file (and
// line) or the override.
OdometryConfig layeredConfig(const ConfigSources& sources,
                             std::vector<std::string>* notices = nullptr);

}  // namespace cfear
