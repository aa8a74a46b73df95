#include "cfear/io/config_file.h"

#include <fstream>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/input_file.h"
#include "cfear/odometry/config_text.h"

namespace cfear {

OdometryConfig layeredConfig(const ConfigSources& sources, std::vector<std::string>* notices) {
  OdometryConfig config = presetConfig(sources.preset, sources.dataset);
  std::vector<std::string> said;
  if (!sources.config_file.empty()) {
    std::ifstream in =
        openInputFile(sources.config_file, "configuration file", kMaxSettingsFileBytes);
    std::stringstream text;
    text << in.rdbuf();
    for (auto& n : applyConfigText(text.str(), sources.config_file, config, sources.dataset))
      said.push_back(n);
  }
  std::stringstream list(sources.overrides);
  for (std::string item; std::getline(list, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw Error("", "--set needs key=value, got '" + item + "'");
    for (auto& n : setConfigValue(config, item.substr(0, eq), item.substr(eq + 1)))
      said.push_back("--set: " + n);
  }
  validateConfig(config);
  if (notices) *notices = said;
  return config;
}

}  // namespace cfear
