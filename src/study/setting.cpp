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

Setting settingFromName(const std::string& name) {
  Setting s;
  std::size_t start = 0, plus = name.find('+');
  s.preset = name.substr(0, plus);
  while (plus != std::string::npos) {
    start = plus + 1;
    plus = name.find('+', start);
    const std::string item = name.substr(start, plus == std::string::npos ? plus : plus - start);
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(name, "not a setting name (expected preset+key=value+...)");
    s.values.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  if (s.preset.empty()) throw Error(name, "not a setting name (no preset)");
  return s;
}

}  // namespace cfear::study
