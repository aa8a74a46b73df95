#pragma once
// The summary figures the tools report, e.g. of time per scan.
#include <vector>

namespace cfear {

// The median (the upper one of an even count); NaN if empty.
double medianOf(std::vector<double> values);

}  // namespace cfear
