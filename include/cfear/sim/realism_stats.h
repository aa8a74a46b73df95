#pragma once
// The figures that put simulated scans beside real ones (cfear_realism, the realism table of
// docs/simulator.md): per scan the k-strongest points (k = 12, z_min = 60) and their
// intensities, how many lie within 20 m, and how many bins read 0.
#include <cstddef>

#include "cfear/polar_scan.h"

namespace cfear::sim {

struct ScanStatistics {
  double scans = 0, kept = 0, zeros = 0, bins = 0, intensity_sum = 0;
  // Kept intensities in [60,75) [75,90) [90,105) [105,120) [120,135) and >= 135.
  double histogram[6] = {0};
  double near20 = 0;  // kept points within 20 m

  void add(const PolarScan& scan);
  double keptPerScan() const { return kept / scans; }
  double meanIntensity() const { return intensity_sum / kept; }
  double percentWithin20m() const { return 100 * near20 / kept; }
  double percentZeroBins() const { return 100 * zeros / bins; }
  double percentInBand(int band) const { return 100 * histogram[band] / kept; }
};

}  // namespace cfear::sim
