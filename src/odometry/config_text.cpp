#include "cfear/odometry/config_text.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "cfear/error.h"
#include "features/param_bounds.h"
#include "text_fields.h"

namespace cfear {

namespace {

// The values a parameter may take. Bounds are physical (an 8-bit intensity, a positive
// radius) or keep the pipeline out of trouble it cannot report well (a 1e-9 m grid would make
// billions of cells; a zero loss scale divides by zero).
struct Range {
  double lo, hi;
  bool lo_open = false;  // lo itself excluded
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string text() const {
    return std::string(lo_open ? "> " : ">= ") + exactNumber(lo) + " and <= " + exactNumber(hi);
  }
  static std::string exactNumber(double v);
};
Range positive(double hi) { return {0, hi, true}; }
Range within(double lo, double hi) { return {lo, hi, false}; }

struct Field {
  std::string key;
  std::function<std::string(const OdometryConfig&)> get;
  std::function<void(OdometryConfig&, const std::string&)> set;
  std::function<double(const OdometryConfig&)> value;  // numbers and counts; else empty
  Range range{0, 0};
};

// The shortest text that reads back as the same double.
std::string exactText(double v) {
  char text[32];
  for (const int digits : {15, 16, 17}) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

std::string Range::exactNumber(double v) { return exactText(v); }

void requireInRange(const std::string& key, const Range& range, double v) {
  if (!range.contains(v))
    throw Error("", key + " must be " + range.text() + " (got " + exactText(v) + ")");
}

template <typename Access>
Field number(const std::string& key, Access access, Range range) {
  return {key, [=](const OdometryConfig& c) { return exactText(access(c)); },
          [=](OdometryConfig& c, const std::string& v) {
            double x = 0;
            if (!detail::parseFiniteDouble(v, x))
              throw Error("", key + " needs a number, got '" + v + "'");
            requireInRange(key, range, x);
            access(c) = x;
          },
          [=](const OdometryConfig& c) { return static_cast<double>(access(c)); }, range};
}
template <typename Access>
Field count(const std::string& key, Access access, Range range) {
  return {key, [=](const OdometryConfig& c) { return std::to_string(access(c)); },
          [=](OdometryConfig& c, const std::string& v) {
            std::int64_t x = 0;
            if (!detail::parseInt64(v, x))
              throw Error("", key + " needs a whole number, got '" + v + "'");
            requireInRange(key, range, static_cast<double>(x));
            access(c) = static_cast<int>(x);
          },
          [=](const OdometryConfig& c) { return static_cast<double>(access(c)); }, range};
}
template <typename Access>
Field flag(const std::string& key, Access access) {
  return {key,
          [=](const OdometryConfig& c) { return std::string(access(c) ? "true" : "false"); },
          [=](OdometryConfig& c, const std::string& v) {
            if (v == "true" || v == "1" || v == "on")
              access(c) = true;
            else if (v == "false" || v == "0" || v == "off")
              access(c) = false;
            else
              throw Error("", key + " needs true or false, got '" + v + "'");
          },
          {},
          {0, 0}};
}

// A member of either constness: the same accessor reads and writes it.
#define CFEAR_MEMBER(path) \
  [](auto& c) -> auto& { return c.path; }

// One key per member of OdometryConfig and its parts, named as the member is (the parts' member
// names do not collide, so the keys are flat).
const std::vector<Field>& fields() {
  static const std::vector<Field> kFields = {
      {"preset",
       [](const OdometryConfig& c) { return c.preset; },
       [](OdometryConfig& c, const std::string& v) { c.preset = v; },
       {},
       {0, 0}},
      // KStrongestParams (docs/method.md, step 1)
      count("k", CFEAR_MEMBER(filter.k), within(bounds::kK.lo, bounds::kK.hi)),
      number("z_min", CFEAR_MEMBER(filter.z_min), within(bounds::kZmin.lo, bounds::kZmin.hi)),
      number("min_distance_m", CFEAR_MEMBER(filter.min_distance_m),
             within(bounds::kMinDistance.lo, bounds::kMinDistance.hi)),
      // docs/method.md, step 2
      flag("motion_compensation", CFEAR_MEMBER(motion_compensation)),
      // SurfaceFeatureParams (docs/method.md, step 3)
      number("grid_resolution_m", CFEAR_MEMBER(features.grid_resolution_m),
             within(bounds::kGridResolution.lo, bounds::kGridResolution.hi)),
      count("min_points_per_cell", CFEAR_MEMBER(features.min_points_per_cell),
            within(bounds::kMinPointsPerCell.lo, bounds::kMinPointsPerCell.hi)),
      flag("intensity_weighting", CFEAR_MEMBER(features.intensity_weighting)),
      number("intensity_offset", CFEAR_MEMBER(features.intensity_offset),
             within(bounds::kIntensityOffset.lo, bounds::kIntensityOffset.hi)),
      number("max_condition", CFEAR_MEMBER(features.max_condition),
             within(bounds::kMaxCondition.lo, bounds::kMaxCondition.hi)),
      number("min_eigen_product", CFEAR_MEMBER(features.min_eigen_product),
             within(bounds::kMinEigenProduct.lo, bounds::kMinEigenProduct.hi)),
      // RegistrationParams (docs/method.md, step 4)
      {"cost",
       [](const OdometryConfig& c) { return costTypeName(c.registration.cost); },
       [](OdometryConfig& c, const std::string& v) { c.registration.cost = costTypeFromName(v); },
       {},
       {0, 0}},
      {"loss",
       [](const OdometryConfig& c) { return lossTypeName(c.registration.loss); },
       [](OdometryConfig& c, const std::string& v) { c.registration.loss = lossTypeFromName(v); },
       {},
       {0, 0}},
      number("loss_scale", CFEAR_MEMBER(registration.loss_scale), positive(100)),
      flag("coarse_to_fine", CFEAR_MEMBER(registration.coarse_to_fine)),
      flag("similarity_weights", CFEAR_MEMBER(registration.similarity_weights)),
      number("regularization", CFEAR_MEMBER(registration.regularization), within(0, 1e6)),
      number("normal_gate_deg", CFEAR_MEMBER(registration.normal_gate_deg), positive(180)),
      number("first_radius_m", CFEAR_MEMBER(registration.first_radius_m), positive(100)),
      number("radius_m", CFEAR_MEMBER(registration.radius_m), positive(100)),
      number("fine_radius_m", CFEAR_MEMBER(registration.fine_radius_m), positive(100)),
      count("max_outer_iterations", CFEAR_MEMBER(registration.max_outer_iterations),
            within(1, 1000)),
      count("min_outer_iterations", CFEAR_MEMBER(registration.min_outer_iterations),
            within(0, 1000)),
      count("max_inner_iterations", CFEAR_MEMBER(registration.max_inner_iterations),
            within(1, 1000)),
      number("relative_cost_epsilon", CFEAR_MEMBER(registration.relative_cost_epsilon),
             positive(1)),
      number("translation_epsilon_m", CFEAR_MEMBER(registration.translation_epsilon_m),
             positive(10)),
      number("rotation_epsilon_rad", CFEAR_MEMBER(registration.rotation_epsilon_rad), positive(1)),
      count("min_correspondences", CFEAR_MEMBER(registration.min_correspondences),
            within(3, 1000000)),
      number("min_normal_spread", CFEAR_MEMBER(registration.min_normal_spread), within(0, 1)),
      flag("slide_along_points", CFEAR_MEMBER(registration.slide_along_points)),
      number("slide_min_prominence", CFEAR_MEMBER(registration.slide_min_prominence), within(0, 1)),
      number("slide_window_m", CFEAR_MEMBER(registration.slide_window_m), positive(100)),
      number("slide_min_gain", CFEAR_MEMBER(registration.slide_min_gain), within(0, 1)),
      number("slide_max_spread", CFEAR_MEMBER(registration.slide_max_spread), within(0, 1)),
      count("slide_keyframes", CFEAR_MEMBER(registration.slide_keyframes), within(1, 100)),
      count("slide_peaks_per_azimuth", CFEAR_MEMBER(slide_points.peaks_per_azimuth),
            within(0, 4096)),
      number("slide_peak_separation_m", CFEAR_MEMBER(slide_points.min_separation_m),
             within(bounds::kPeakSeparation.lo, bounds::kPeakSeparation.hi)),
      // docs/method.md, steps 5 and 6
      count("max_keyframes", CFEAR_MEMBER(max_keyframes), within(1, 1000)),
      number("keyframe_distance_m", CFEAR_MEMBER(keyframe_distance_m), within(0, 1000)),
      number("keyframe_angle_deg", CFEAR_MEMBER(keyframe_angle_deg), within(0, 180)),
      number("max_speed_mps", CFEAR_MEMBER(max_speed_mps), positive(1000)),
      number("max_acceleration_mps2", CFEAR_MEMBER(max_acceleration_mps2), positive(10000)),
  };
  return kFields;
}

// Keys of earlier versions, still read from old config.txt files.
struct Deprecated {
  const char* old_key;
  const char* key;
};
constexpr Deprecated kDeprecated[] = {{"keyframes", "max_keyframes"}};

#undef CFEAR_MEMBER

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<std::string> configKeys() {
  std::vector<std::string> keys;
  for (const Field& f : fields()) keys.push_back(f.key);
  return keys;
}

std::vector<std::string> setConfigValue(OdometryConfig& config, const std::string& given_key,
                                        const std::string& value) {
  std::string key = given_key;
  std::vector<std::string> notices;
  for (const Deprecated& d : kDeprecated)
    if (key == d.old_key) {
      key = d.key;
      notices.push_back("warning: '" + given_key + "' is deprecated, use '" + key + "'");
    }
  if (key == "preset")  // a preset is every value at once, not one of them
    throw Error("",
                "preset cannot be set as one value; choose it with --preset (or as the first "
                "line of a configuration file)");
  for (const Field& f : fields()) {
    if (f.key != key) continue;
    f.set(config, value);
    return notices;
  }
  throw Error("", "unknown parameter '" + key + "'");
}

void validateConfig(const OdometryConfig& config) {
  for (const Field& f : fields())
    if (f.value) requireInRange(f.key, f.range, f.value(config));
  const RegistrationParams& r = config.registration;
  if (r.min_outer_iterations > r.max_outer_iterations)
    throw Error("", "min_outer_iterations (" + std::to_string(r.min_outer_iterations) +
                        ") must not exceed max_outer_iterations (" +
                        std::to_string(r.max_outer_iterations) + ")");
}

std::string configToText(const OdometryConfig& config) {
  std::string text;
  for (const Field& f : fields()) text += f.key + " = " + f.get(config) + "\n";
  return text;
}

std::vector<std::string> applyConfigText(const std::string& text, const std::string& source,
                                         OdometryConfig& config, DatasetKind dataset) {
  std::vector<std::string> notices;
  std::istringstream in(text);
  std::string line;
  bool first_key = true;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) detail::failAt(source, n, "expected 'key = value'");
    const std::string key = trimmed(line.substr(0, eq)), value = trimmed(line.substr(eq + 1));
    try {
      if (key == "preset") {
        // Applies the preset: every parameter to its value, the lines after it then override.
        if (!first_key) throw Error("", "preset must come before every other key");
        config = presetConfig(value, dataset);
      } else {
        for (const auto& notice : setConfigValue(config, key, value))
          notices.push_back(source + ":" + std::to_string(n + 1) + ": " + notice);
      }
    } catch (const Error& e) {
      detail::failAt(source, n, e.what());
    }
    first_key = false;
  }
  return notices;
}

}  // namespace cfear
