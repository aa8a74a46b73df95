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

// RADIATE polar PNG (Navtech_Polar/NNNNNN.png): 576 rows (range) x 400 columns (azimuth),
// no metadata, so the frame's time comes from Navtech_Polar.txt. Azimuth a lies at
// 2 pi (a + 0.5) / 400, clockwise from the vehicle's forward axis; the frame time is taken
// as the last azimuth's, the others spaced evenly over a nominal 0.25 s sweep before it
// (docs/datasets.md, "RADIATE", says why).
PolarScan decodeRadiatePolarPng(const std::string& path, std::int64_t frame_time_ns,
                                double resolution_override_m = 0);
// The azimuth times decodeRadiatePolarPng assigns to a frame stamped `frame_time_ns`.
std::vector<std::int64_t> radiateAzimuthTimes_us(std::int64_t frame_time_ns);
// A Navtech_Polar.txt time "<seconds>.<nanoseconds>" (e.g. 1574859771.744660272), read digit
// by digit into integer ns (a double holds only ~16 digits: 1.6e18 ns would lose ~200 ns).
// The recorder printed the nanoseconds as an integer without leading zeros, so a fraction of
// fewer than 9 digits counts nanoseconds (".5123" is 5123 ns), as the RADIATE SDK reads it.
// False for anything else (a sign, no '.', more than 9 fraction digits, outside the
// +-2^62 ns of cfear/timestamp.h).
bool parseRadiateTime_ns(const std::string& text, std::int64_t& time_ns);

}  // namespace cfear
