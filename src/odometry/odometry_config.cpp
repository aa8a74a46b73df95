#include "cfear/odometry/odometry_config.h"

#include <functional>
#include <map>
#include <sstream>

#include "cfear/error.h"
#include "io/text_fields.h"

namespace cfear {

std::vector<std::string> presetNames() {
  return {"cfear-1", "cfear-2", "cfear-3", "cfear-3-p2d", "cfear-ctf", "cfear-ctf-s10"};
}

OdometryConfig presetConfig(const std::string& name, DatasetKind dataset) {
  OdometryConfig c;
  c.preset = name;
  RegistrationParams& r = c.registration;
  r.loss = LossType::kHuber;
  r.loss_scale = 0.1;
  if (name == "cfear-1" || name == "cfear-2") {
    c.filter.k = 12;
    c.filter.z_min = dataset == DatasetKind::kMulran ? 70 : 60;
    c.features.resolution_m = 3.5;
    c.features.intensity_weighting = false;
    c.keyframes = name == "cfear-1" ? 1 : 3;
    r.cost = CostType::kP2L;
    r.regularization = 1.0;
  } else if (name == "cfear-3") {
    c.filter.k = 40;
    c.filter.z_min = 60;
    c.features.resolution_m = 3.0;
    c.keyframes = 4;
    r.cost = CostType::kP2P;
    r.regularization = 1.0;
  } else if (name == "cfear-3-p2d" || name == "cfear-ctf" || name == "cfear-ctf-s10") {
    c.filter.k = 12;
    c.filter.z_min = 60;
    c.features.resolution_m = 3.0;
    c.keyframes = name == "cfear-ctf-s10" ? 10 : 4;
    r.cost = CostType::kP2D;
    r.coarse_to_fine = name != "cfear-3-p2d";
    r.regularization = dataset == DatasetKind::kBoreas ? 1.0 : 0.1;
  } else {
    throw Error(
        "", "unknown preset '" + name +
                "' (expected cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf or cfear-ctf-s10)");
  }
  return c;
}

namespace {

struct Field {
  std::function<std::string(const OdometryConfig&)> get;
  std::function<void(OdometryConfig&, const std::string&)> set;
};

double toNumber(const std::string& key, const std::string& v) {
  double x = 0;
  if (!detail::parseFiniteDouble(v, x)) throw Error("", key + " needs a number, got '" + v + "'");
  return x;
}
int toInt(const std::string& key, const std::string& v) {
  std::int64_t x = 0;
  if (!detail::parseInt64(v, x) || x < 0 || x > 1000000)
    throw Error("", key + " needs a whole number >= 0, got '" + v + "'");
  return static_cast<int>(x);
}
bool toBool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "on") return true;
  if (v == "false" || v == "0" || v == "off") return false;
  throw Error("", key + " needs true or false, got '" + v + "'");
}
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const std::map<std::string, Field>& fields() {
#define CFEAR_NUM(key, member)                                                         \
  {                                                                                    \
    key, {                                                                             \
      [](const OdometryConfig& c) { return num(c.member); },                           \
          [](OdometryConfig& c, const std::string& v) { c.member = toNumber(key, v); } \
    }                                                                                  \
  }
#define CFEAR_INT(key, member)                                                      \
  {                                                                                 \
    key, {                                                                          \
      [](const OdometryConfig& c) { return std::to_string(c.member); },             \
          [](OdometryConfig& c, const std::string& v) { c.member = toInt(key, v); } \
    }                                                                               \
  }
#define CFEAR_BOOL(key, member)                                                         \
  {                                                                                     \
    key, {                                                                              \
      [](const OdometryConfig& c) { return std::string(c.member ? "true" : "false"); }, \
          [](OdometryConfig& c, const std::string& v) { c.member = toBool(key, v); }    \
    }                                                                                   \
  }
  static const std::map<std::string, Field> kFields = {
      {"preset",
       {[](const OdometryConfig& c) { return c.preset; },
        [](OdometryConfig& c, const std::string& v) { c.preset = v; }}},
      CFEAR_INT("k", filter.k),
      CFEAR_NUM("z_min", filter.z_min),
      CFEAR_NUM("min_distance_m", filter.min_distance_m),
      CFEAR_BOOL("motion_compensation", motion_compensation),
      CFEAR_NUM("grid_resolution_m", features.resolution_m),
      CFEAR_INT("min_points_per_cell", features.min_points),
      CFEAR_BOOL("intensity_weighting", features.intensity_weighting),
      {"cost",
       {[](const OdometryConfig& c) { return costTypeName(c.registration.cost); },
        [](OdometryConfig& c, const std::string& v) {
          c.registration.cost = costTypeFromName(v);
        }}},
      {"loss",
       {[](const OdometryConfig& c) { return lossTypeName(c.registration.loss); },
        [](OdometryConfig& c, const std::string& v) {
          c.registration.loss = lossTypeFromName(v);
        }}},
      CFEAR_NUM("loss_scale", registration.loss_scale),
      CFEAR_BOOL("coarse_to_fine", registration.coarse_to_fine),
      CFEAR_BOOL("similarity_weights", registration.similarity_weights),
      CFEAR_NUM("regularization", registration.regularization),
      CFEAR_NUM("normal_gate_deg", registration.normal_gate_deg),
      CFEAR_NUM("first_radius_m", registration.first_radius_m),
      CFEAR_NUM("radius_m", registration.radius_m),
      CFEAR_NUM("fine_radius_m", registration.fine_radius_m),
      CFEAR_INT("max_outer_iterations", registration.max_outer),
      CFEAR_INT("max_inner_iterations", registration.max_inner),
      CFEAR_INT("min_correspondences", registration.min_correspondences),
      CFEAR_NUM("min_normal_spread", registration.min_normal_spread),
      CFEAR_INT("keyframes", keyframes),
      CFEAR_NUM("keyframe_distance_m", keyframe_distance_m),
      CFEAR_NUM("keyframe_angle_deg", keyframe_angle_deg),
      CFEAR_NUM("max_speed_mps", max_speed_mps),
      CFEAR_NUM("max_acceleration_mps2", max_acceleration_mps2),
  };
#undef CFEAR_NUM
#undef CFEAR_INT
#undef CFEAR_BOOL
  return kFields;
}

}  // namespace

void setConfigValue(OdometryConfig& config, const std::string& key, const std::string& value) {
  const auto it = fields().find(key);
  if (it == fields().end()) throw Error("", "unknown parameter '" + key + "'");
  it->second.set(config, value);
  if (config.keyframes < 1) throw Error("", "keyframes must be at least 1");
  if (config.filter.k < 1) throw Error("", "k must be at least 1");
  if (!(config.features.resolution_m > 0)) throw Error("", "grid_resolution_m must be positive");
}

std::string configToText(const OdometryConfig& config) {
  std::string text;
  for (const auto& [key, field] : fields()) text += key + " = " + field.get(config) + "\n";
  return text;
}

void applyConfigText(const std::string& text, const std::string& source, OdometryConfig& config) {
  std::istringstream in(text);
  std::string line;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) detail::failAt(source, n, "expected 'key = value'");
    const auto trim = [](std::string s) {
      const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    try {
      setConfigValue(config, trim(line.substr(0, eq)), trim(line.substr(eq + 1)));
    } catch (const Error& e) {
      detail::failAt(source, n, e.what());
    }
  }
}

}  // namespace cfear
