#pragma once
// A setting of a study: a preset and the values the grid gives some of its keys. Its name is
// the job folder's name, stable across runs and machines: the preset, then "+key=value" per
// grid key in the study file's order (cfear-3-p2d+max_keyframes=4+k_strongest=12).
#include <string>
#include <utility>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/study/study_file.h"

namespace cfear::study {

struct Setting {
  std::string preset;
  std::vector<std::pair<std::string, std::string>> values;  // grid key -> value text
  std::string name() const;
};

// Every preset times every combination of the grid, the first grid key varying slowest.
// Throws cfear::Error naming the study file when that is over kMaxSettings.
constexpr long kMaxSettings = 10000;
std::vector<Setting> expandSettings(const StudyDefinition& study);

// The preset for `dataset` with the setting's values applied and validated like every other
// configuration (config_text.h). Throws cfear::Error naming the key and its range.
OdometryConfig settingConfig(const Setting& setting, DatasetKind dataset);

}  // namespace cfear::study
