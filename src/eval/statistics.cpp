#include "cfear/eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cfear {

double medianOf(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

double percentileOf(std::vector<double> values, double percent) {
  if (values.empty() || !(percent >= 0 && percent <= 100))
    return std::numeric_limits<double>::quiet_NaN();
  // Nearest rank: the smallest value with at least `percent` % of the values at or below it.
  const double rank = std::ceil(percent / 100.0 * static_cast<double>(values.size()));
  const std::size_t index = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(index);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace cfear
