#pragma once
// A polar scan drawn as a top-down Cartesian image (sensor at the centre, x up, y left, as
// a driver sees the road ahead), for looking at scans and comparing simulated with real.
#include <string>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/polar_scan.h"

namespace cfear {

struct CartesianImageParams {
  int size_px = 640;          // square image
  double half_width_m = 80;   // metres from the centre to the image edge
  bool mark_filtered = true;  // draw the k-strongest points in red over the gray scan
  // Surface points (in the scan frame) drawn as green dots with their normals, if given.
  const std::vector<SurfaceFeature>* features = nullptr;
};

// Writes the image (PNG or JPEG by the extension, atomically); throws cfear::Error naming
// the file on failure.
void writeCartesianImage(const PolarScan& scan, const std::string& path,
                         const CartesianImageParams& params = {});

}  // namespace cfear
