#pragma once
// The odometry configuration as text, "key = value" lines with one key per parameter, each
// with its range. config.txt, which every run writes, reads back to the same values. (A run's
// configuration put together from a preset, a file and overrides: cfear/io/config_file.h.)
#include <string>
#include <vector>

#include "cfear/dataset_kind.h"
#include "cfear/odometry/odometry_config.h"

namespace cfear {

std::string configToText(const OdometryConfig& config);
// Applies the lines of `text`; `source` names it in errors ("<source>:<line>: ..."). Unknown
// keys and bad values throw cfear::Error. A "preset = NAME" line, allowed only before every
// other key, applies that preset (for `dataset`). Returns one notice per deprecated key used.
std::vector<std::string> applyConfigText(const std::string& text, const std::string& source,
                                         OdometryConfig& config,
                                         DatasetKind dataset = DatasetKind::kOxford);
// Sets one parameter by key; throws cfear::Error for unknown keys, for values outside the
// parameter's range (the message names the key and the range), and for "preset" (a preset is
// every value at once: presetConfig). A deprecated key still works and yields a notice.
std::vector<std::string> setConfigValue(OdometryConfig& config, const std::string& key,
                                        const std::string& value);
// Throws cfear::Error naming the first parameter outside its range, or values that contradict
// each other (min_outer_iterations above max_outer_iterations).
void validateConfig(const OdometryConfig& config);
// Every key, in the order configToText writes them.
std::vector<std::string> configKeys();

}  // namespace cfear
