#include "cfear/render/plot_scales.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cfear::render {

namespace {

// A tick exactly at the axis end counts as inside it despite rounding (k x 0.1 is not exact).
constexpr double kRelativeSlack = 1e-9;

// The 1-2-5 value (..., 0.5, 1, 2, 5, 10, ...) at or above `x` > 0.
double niceAtOrAbove(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= x * (1 - kRelativeSlack)) return m * decade;
  return 10 * decade;
}

std::string label(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v == 0 ? 0.0 : v);  // never "-0"
  return text;
}

std::string shortest(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Mantissas m x 10^k inside [lo, hi], labelled.
AxisTicks decadeTicks(double lo, double hi, const std::vector<int>& mantissas, int decade_step) {
  AxisTicks t;
  const int first = static_cast<int>(std::floor(std::log10(lo)));
  const int last = static_cast<int>(std::ceil(std::log10(hi)));
  for (int k = first; k <= last; ++k) {
    if (decade_step > 1 && ((k % decade_step) + decade_step) % decade_step != 0) continue;
    for (const int m : mantissas) {
      const double v = m * std::pow(10.0, k);
      if (v < lo * (1 - kRelativeSlack) || v > hi * (1 + kRelativeSlack)) continue;
      t.positions.push_back(v);
      t.labels.push_back(shortest(v));
    }
  }
  return t;
}

}  // namespace

AxisTicks linearTicks(double lo, double hi, bool whole_numbers, int max_ticks) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo) || max_ticks < 2) return {};
  double step = niceAtOrAbove((hi - lo) / (max_ticks - 1));
  if (whole_numbers) step = std::max(step, 1.0);
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  AxisTicks t;
  const double slack = kRelativeSlack * (hi - lo);
  for (long long i = static_cast<long long>(std::ceil((lo - slack) / step)); i * step <= hi + slack;
       ++i) {
    if (t.positions.size() > static_cast<std::size_t>(max_ticks)) break;  // rounding guard
    t.positions.push_back(static_cast<double>(i) * step);
    t.labels.push_back(label(t.positions.back(), decimals));
  }
  return t;
}

AxisTicks logTicks(double lo, double hi, int max_ticks) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo > 0 && hi > lo)) return {};
  const auto fits = [&](const AxisTicks& t) {
    return t.positions.size() <= static_cast<std::size_t>(max_ticks);
  };
  AxisTicks t = decadeTicks(lo, hi, {1, 2, 3, 4, 5, 6, 7, 8, 9}, 1);
  if (t.positions.size() < 2) return linearTicks(lo, hi, false, 5);
  if (fits(t)) return t;
  t = decadeTicks(lo, hi, {1, 2, 5}, 1);
  if (fits(t)) return t;
  const int decades = static_cast<int>(std::ceil(std::log10(hi / lo)));
  return decadeTicks(lo, hi, {1}, std::max(1, (decades + max_ticks - 1) / max_ticks));
}

BulkRange bulkRange(std::vector<double> values, double percentile, double headroom) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  BulkRange r;
  r.percentile = percentile, r.headroom = headroom;
  if (values.empty()) return r;
  std::sort(values.begin(), values.end());
  r.max = values.back();
  const double rank = std::ceil(percentile / 100.0 * static_cast<double>(values.size()));
  const std::size_t index =
      static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  const double top = headroom * values[index];
  if (r.max <= top || top <= 0) {
    r.top = r.max > 0 ? 1.05 * r.max : 1.0;
    return r;
  }
  r.top = top;
  r.above =
      static_cast<std::size_t>(values.end() - std::upper_bound(values.begin(), values.end(), top));
  return r;
}

std::string timingTitle(const BulkRange& range, std::size_t scans) {
  if (range.above == 0) return "Time per scan, stage by stage";
  char text[256];
  std::snprintf(text, sizeof text,
                "Time per scan, stage by stage (y cut at %g x the %gth percentile of the total: "
                "%zu of %zu scans above, up to %.1f ms)",
                range.headroom, range.percentile, range.above, scans, range.max);
  return text;
}

double scaleBarLength_m(double view_width_m) {
  if (!(std::isfinite(view_width_m) && view_width_m > 0)) return 1;
  const double fifth = view_width_m / 5;
  const double nice = niceAtOrAbove(fifth);
  if (nice <= fifth * (1 + kRelativeSlack)) return nice;
  // One 1-2-5 step down: 5 -> 2 -> 1 -> 0.5 ...
  const double decade = std::pow(10.0, std::floor(std::log10(nice) + kRelativeSlack));
  const double mantissa = nice / decade;
  return mantissa > 4.5 ? 2 * decade : mantissa > 1.5 ? decade : 0.5 * decade;
}

}  // namespace cfear::render
