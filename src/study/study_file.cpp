#include "cfear/study/study_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/input_file.h"
#include "text_fields.h"

namespace fs = std::filesystem;

namespace cfear::study {
namespace {

// "<file>:<line>" of a node (yaml-cpp counts lines from 0).
std::string at(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1);
}

// A mapping's key as text; a list or a mapping as a key ({[a, b]: 1}) is refused by name.
std::string keyText(const std::string& file, const YAML::Node& key) {
  if (!key.IsScalar())
    throw Error(at(file, key), "a key must be a single word, not a list or mapping");
  return key.Scalar();
}

void requireKeys(const std::string& file, const YAML::Node& map, const std::set<std::string>& known,
                 const char* what) {
  if (!map.IsMap()) throw Error(at(file, map), std::string(what) + " must be a mapping");
  std::set<std::string> seen;  // yaml-cpp keeps the first of two equal keys, silently
  for (const auto& item : map) {
    const std::string key = keyText(file, item.first);
    if (!seen.insert(key).second)
      throw Error(at(file, item.first), "'" + key + "' is given twice in " + what);
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw Error(at(file, item.first),
                  "unknown key '" + key + "' in " + what + " (known: " + list + ")");
    }
  }
}

std::string scalar(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty())
    throw Error(at(file, node), "'" + key + "' must be a single value");
  return node.Scalar();
}

std::size_t count(const std::string& file, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar(file, node, key);
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 0)
    throw Error(at(file, node), "'" + key + "' must be a whole number >= 0, not '" + text + "'");
  return static_cast<std::size_t>(v);
}

// A scalar or a list of scalars, as text.
std::vector<std::string> list(const std::string& file, const YAML::Node& node,
                              const std::string& key) {
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(scalar(file, node, key));
  } else if (node.IsSequence()) {
    for (const auto& item : node) out.push_back(scalar(file, item, key));
  } else {
    throw Error(at(file, node), "'" + key + "' must be a value or a list of values");
  }
  if (out.empty()) throw Error(at(file, node), "'" + key + "' is an empty list");
  return out;
}

double number(const std::string& file, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar(file, node, key);
  double v = 0;
  if (!detail::parseFiniteDouble(text, v))
    throw Error(at(file, node), "'" + key + "' must be a finite number, not '" + text + "'");
  return v;
}

// The shortest text that reads back as `v` (so 0.1 stays "0.1", not 0.10000000000000001);
// whole numbers in full ("10", not %g's "1e+01", whose + a folder name of a setting cannot hold).
std::string shortest(double v) {
  char text[64];
  if (std::abs(v) < 1e15 && v == std::floor(v)) {
    std::snprintf(text, sizeof text, "%.0f", v);
    return text;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

// {from, to, step}: from, from + step, ... up to to (inclusive, within a millionth of a step).
std::vector<std::string> range(const std::string& file, const YAML::Node& node,
                               const std::string& key) {
  requireKeys(file, node, {"from", "to", "step"}, ("the range of '" + key + "'").c_str());
  for (const char* part : {"from", "to", "step"})
    if (!node[part]) throw Error(at(file, node), "the range of '" + key + "' needs '" + part + "'");
  const double from = number(file, node["from"], key), to = number(file, node["to"], key),
               step = number(file, node["step"], key);
  if (!(step > 0)) throw Error(at(file, node), "the range of '" + key + "' needs a step > 0");
  if (to < from) throw Error(at(file, node), "the range of '" + key + "' ends before it starts");
  const double steps = (to - from) / step;
  if (steps > 1000) throw Error(at(file, node), "the range of '" + key + "' has over 1000 values");
  // from + i * step in binary gives 0.30000000000000004 for 0.1 + 2 * 0.1: round each value
  // to the decimals the range was written with, so job folders get the names users wrote.
  const auto decimals = [&](const char* part) {
    const std::string text = node[part].Scalar();
    const auto dot = text.find('.');
    return dot == std::string::npos || text.find_first_of("eE") != std::string::npos
               ? 0
               : static_cast<int>(text.size() - dot - 1);
  };
  const int places = std::max({decimals("from"), decimals("to"), decimals("step")});
  std::vector<std::string> out;
  for (long i = 0; i <= static_cast<long>(std::floor(steps + 1e-6)); ++i) {
    const double v = from + static_cast<double>(i) * step;
    if (places == 0) {
      out.push_back(shortest(v));
      continue;
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", places, v);
    out.push_back(shortest(std::strtod(text, nullptr)));
  }
  return out;
}

SequenceGroup group(const std::string& file, const fs::path& base, const YAML::Node& node) {
  requireKeys(file, node, {"dataset", "root", "take", "seeds"}, "a sequences entry");
  SequenceGroup g;
  g.where = at(file, node);
  if (!node["dataset"]) throw Error(g.where, "a sequences entry needs 'dataset'");
  g.dataset = scalar(file, node["dataset"], "dataset");
  const bool sim = g.dataset == "sim";
  if (node["root"]) {
    if (sim) throw Error(at(file, node["root"]), "a sim entry has no 'root'");
    g.root = (base / scalar(file, node["root"], "root")).lexically_normal().string();
  } else if (!sim) {
    throw Error(g.where, "a " + g.dataset + " entry needs 'root' (a dataset root or sequence)");
  }
  if (node["take"])
    g.take = list(file, node["take"], "take");
  else if (sim)
    throw Error(g.where, "a sim entry needs 'take' (input specs such as sim:urban:1500)");
  else
    g.take = {"all"};
  if (node["seeds"]) {
    if (!sim) throw Error(at(file, node["seeds"]), "'seeds' applies to sim entries only");
    for (const auto& s : list(file, node["seeds"], "seeds")) {
      std::int64_t v = 0;
      if (!detail::parseInt64(s, v) || v < 0 || v > 4294967295LL)
        throw Error(at(file, node["seeds"]), "a seed must be a whole number, not '" + s + "'");
      g.seeds.push_back(static_cast<std::uint32_t>(v));
    }
  }
  if (sim && g.seeds.empty()) g.seeds = {7};
  if (sim)  // a trajectory named by a relative path is found beside the study file
    for (auto& spec : g.take)
      if (spec.rfind("sim-along:", 0) == 0 && fs::path(spec.substr(10)).is_relative())
        spec = "sim-along:" + (base / spec.substr(10)).lexically_normal().string();
  return g;
}

}  // namespace

namespace {
StudyDefinition studyOf(const YAML::Node& root, const std::string& file);
}  // namespace

StudyDefinition parseStudyText(const std::string& yaml, const std::string& path) {
  const std::string file = fs::absolute(path).lexically_normal().string();
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1), "not YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw Error(file, "the study file is empty");
  try {
    return studyOf(root, file);
  } catch (const YAML::Exception& e) {  // anything the checks below did not foresee
    throw Error(file + ":" + std::to_string(e.mark.line + 1), "not a study file: " + e.msg);
  }
}

namespace {

StudyDefinition studyOf(const YAML::Node& root, const std::string& file) {
  requireKeys(file, root,
              {"study", "output", "max_scans", "settings_per_task", "sequences", "presets", "grid"},
              "the study");
  StudyDefinition s;
  s.file = file;
  const fs::path base = fs::path(file).parent_path();
  if (!root["study"]) throw Error(file, "the study needs a name ('study: NAME')");
  s.name = scalar(file, root["study"], "study");
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      throw Error(at(file, root["study"]),
                  "a study name may hold letters, digits, '-', '_' and '.' only");
  s.output =
      (base / (root["output"] ? scalar(file, root["output"], "output") : "results/" + s.name))
          .lexically_normal()
          .string();
  if (root["max_scans"]) s.max_scans = count(file, root["max_scans"], "max_scans");
  if (root["settings_per_task"])
    s.settings_per_task = count(file, root["settings_per_task"], "settings_per_task");
  if (!root["sequences"] || !root["sequences"].IsSequence() || root["sequences"].size() == 0)
    throw Error(file, "the study needs 'sequences', a list of dataset entries");
  for (const auto& node : root["sequences"]) s.groups.push_back(group(file, base, node));
  s.presets = root["presets"] ? list(file, root["presets"], "presets")
                              : std::vector<std::string>{"cfear-ctf-s10"};
  if (root["grid"]) {
    if (!root["grid"].IsMap()) throw Error(at(file, root["grid"]), "'grid' must be a mapping");
    for (const auto& item : root["grid"]) {
      GridAxis axis;
      axis.key = keyText(file, item.first);
      for (const GridAxis& earlier : s.grid)
        if (earlier.key == axis.key)
          throw Error(at(file, item.first), "'" + axis.key + "' is given twice in the grid");
      axis.where = at(file, item.first);
      axis.values = item.second.IsMap() ? range(file, item.second, axis.key)
                                        : list(file, item.second, axis.key);
      if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() !=
          axis.values.size())
        throw Error(axis.where, "'" + axis.key + "' lists a value twice");
      s.grid.push_back(axis);
    }
  }
  return s;
}

}  // namespace

StudyDefinition readStudyFile(const std::string& path) {
  std::ifstream in = openInputFile(path, "the study file", kMaxSettingsFileBytes);
  std::stringstream text;
  text << in.rdbuf();
  return parseStudyText(text.str(), path);
}

}  // namespace cfear::study
