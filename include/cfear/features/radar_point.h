#pragma once
// One kept detection of a polar scan in Cartesian form: what the k-strongest filter hands to
// motion compensation and the surface points (docs/method.md, steps 1-3). Single precision:
// a Navtech bin is 4-6 cm, far above float's resolution at radar ranges, and the ~5,000
// points of a scan stream through the cache twice as densely.
#include <vector>

namespace cfear {

struct RadarPoint {
  float x_m = 0, y_m = 0;   // in the sensor frame (x forward, y left)
  float intensity = 0;      // raw 0..255
  float time_offset_s = 0;  // azimuth time minus the scan timestamp (negative before mid-sweep)
};

using RadarPoints = std::vector<RadarPoint>;

}  // namespace cfear
