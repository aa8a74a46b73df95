#include "cfear/sim/realism_stats.h"

#include <algorithm>

#include "cfear/features/k_strongest.h"

namespace cfear::sim {

void ScanStatistics::add(const PolarScan& scan) {
  ++scans;
  for (auto v : scan.intensity) zeros += v == 0;
  bins += scan.intensity.size();
  for (const auto& kb : kStrongestBins(scan, {})) {
    const int v = scan.row(kb.azimuth)[kb.bin];
    ++kept;
    intensity_sum += v;
    ++histogram[std::min(5, (v - 60) / 15)];
    near20 += scan.binRange_m(kb.bin) < 20.0;
  }
}

}  // namespace cfear::sim
