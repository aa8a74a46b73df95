#pragma once
// Where a figure's ticks, value range and scale bar go, chosen here instead of by VTK: VTK 9.1
// puts ticks at 2.5, 3.5 ... on an axis of whole-number parameter values, and labels a log axis
// spanning about a decade only at 0.5 and 1. Pure functions (no VTK), so tests can check them.
#include <cstddef>
#include <string>
#include <vector>

namespace cfear::render {

struct AxisTicks {
  std::vector<double> positions;  // data values, ascending, all inside the axis range
  std::vector<std::string> labels;
};

// Ticks of a linear axis over [lo, hi]: the smallest 1-2-5 step (0.1, 0.2, 0.5, 1, 2, 5, 10,
// ...) that gives at most `max_ticks`; with `whole_numbers` (an integer parameter) the step is
// at least 1, so every tick is a whole number.
AxisTicks linearTicks(double lo, double hi, bool whole_numbers, int max_ticks = 11);

// Ticks of a logarithmic axis over [lo, hi] (0 < lo < hi), the densest of these that gives at
// most `max_ticks`: 1 to 9 in every decade (an axis of about a decade, where 1-2-5 would label
// only 0.5, 1 and 2), then 1, 2 and 5, then powers of 10 (every n-th); linear ticks when 1 to 9
// gives fewer than 2 (a range under a factor of 2).
AxisTicks logTicks(double lo, double hi, int max_ticks = 15);

// The top of a y axis that shows the bulk of a series with spikes (scans of a process the
// scheduler preempted): `headroom` x its `percentile` (nearest rank), with the values above it
// counted; if none lies above, the maximum plus 5 %. The 90th, not the 99th: the 2 km demo run
// on a busy 2-core machine had 39 of its 893 scans (4 %) at 5-25 times the median.
struct BulkRange {
  double top = 1;
  std::size_t above = 0;  // values above `top`: drawn clipped at the top
  double max = 0;
  double percentile = 90, headroom = 2;  // how `top` was chosen
};
BulkRange bulkRange(std::vector<double> values, double percentile = 90, double headroom = 2);

// The timing figure's title: what was clipped, if anything.
std::string timingTitle(const BulkRange& range, std::size_t scans);

// A scale bar for a map `view_width_m` wide: the longest 1-2-5 length in metres at most a
// fifth of the view.
double scaleBarLength_m(double view_width_m);

}  // namespace cfear::render
