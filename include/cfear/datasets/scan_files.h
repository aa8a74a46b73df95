#pragma once
// Single-scan decoders for each dataset's on-disk scan file, with the dataset's sensor
// facts (resolution, spin, range offset) applied. The sequence readers use these; they are
// public for files that come alone (the Boreas-RT test frame, a MulRan ray CSV).
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/polar_scan.h"

namespace cfear {

// `resolution_override_m` > 0 replaces the dataset's range resolution.
PolarScan decodeOxfordScan(const std::string& path, double resolution_override_m = 0);
PolarScan decodeBoreasScan(const std::string& path, double resolution_override_m = 0);

// MulRan polar PNG: 3360 rows (range) x 400 columns (azimuth), no metadata. The file name is
// the time (ns) of the last azimuth; the other azimuth times are spaced evenly over a nominal
// 0.25 s sweep. Angles follow the authors' release, theta_a = 2 pi (a + 1) / 400.
PolarScan decodeMulranPolarPng(const std::string& path, double resolution_override_m = 0);
// The azimuth times decodeMulranPolarPng assigns to a scan named `last_azimuth_ns`, and the
// scan timestamp (mid-sweep) they give; the sequence reader stamps the ground truth with it.
std::vector<std::int64_t> mulranAzimuthTimes_us(std::int64_t last_azimuth_ns);
std::int64_t mulranScanTimestamp_us(std::int64_t last_azimuth_ns);

// MulRan "ray" CSV: 400 lines "t_ns, angle_deg, encoder, counter, 3360 intensities".
PolarScan readMulranRayCsv(const std::string& path, double resolution_override_m = 0);

}  // namespace cfear
