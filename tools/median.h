#pragma once
// The median the tools report times with (the upper one of an even count); NaN if empty.
#include <vector>

namespace cfear::cli {

double medianOf(std::vector<double> values);

}  // namespace cfear::cli
