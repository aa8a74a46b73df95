#include "cfear/study/setting.h"

#include "cfear/error.h"
#include "cfear/odometry/config_text.h"

namespace cfear::study {

std::string Setting::name() const {
  std::string name = preset;
  for (const auto& [key, value] : values) name += "+" + key + "=" + value;
  return name;
}

std::vector<Setting> expandSettings(const StudyDefinition& study) {
  // The product of the grid, counted before it is made: each range is bounded, their product
  // is not (three ranges of 1001 values are a billion settings).
  double count = static_cast<double>(study.presets.size());
  for (const GridAxis& axis : study.grid) count *= static_cast<double>(axis.values.size());
  if (count > kMaxSettings)
    throw Error(study.file, "the grid makes " + std::to_string(static_cast<long long>(count)) +
                                " settings, over the limit of " + std::to_string(kMaxSettings) +
                                "; sweep fewer values");
  std::vector<Setting> settings;
  for (const auto& preset : study.presets) {
    std::vector<Setting> grown{Setting{preset, {}}};
    for (const GridAxis& axis : study.grid) {
      std::vector<Setting> next;
      for (const Setting& s : grown)
        for (const auto& value : axis.values) {
          Setting t = s;
          t.values.emplace_back(axis.key, value);
          next.push_back(t);
        }
      grown = next;
    }
    settings.insert(settings.end(), grown.begin(), grown.end());
  }
  return settings;
}

OdometryConfig settingConfig(const Setting& setting, DatasetKind dataset) {
  OdometryConfig config = presetConfig(setting.preset, dataset);
  for (const auto& [key, value] : setting.values) setConfigValue(config, key, value);
  validateConfig(config);
  return config;
}

}  // namespace cfear::study
