#pragma once
// The summary figures the tools report, e.g. of time per scan.
#include <vector>

namespace cfear {

// The median (the upper one of an even count); NaN if empty.
double medianOf(std::vector<double> values);

// The nearest-rank percentile: the smallest value with at least `percent` % of the values at
// or below it (p99 of 100 values is the 99th smallest, of 1,000 the 990th); NaN if empty or
// `percent` is outside [0, 100].
double percentileOf(std::vector<double> values, double percent);

}  // namespace cfear
