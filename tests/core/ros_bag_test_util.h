#pragma once
// Shared by the ROS bag tests: synthetic scans in the Oxford layout, a field-by-field scan
// comparison, and the one-line check of an error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "cfear/angles.h"
#include "cfear/polar_scan.h"

namespace cfear::test {

// `azimuths` rows with Oxford's encoder pattern (13 + 14 a for 400 rows) and azimuth period
// (about 632 us), starting at `first_us`; bins hold a pattern that differs per row.
inline PolarScan syntheticScan(std::int64_t first_us, int azimuths = 400, int bins = 64) {
  PolarScan scan;
  scan.num_azimuths = azimuths;
  scan.num_bins = bins;
  const int step = 5600 / azimuths;
  for (int a = 0; a < azimuths; ++a) {
    const int encoder = (step - 1 + step * a) % 5600;
    scan.azimuth_rad.push_back(cfear::kTwoPi * encoder / 5600);
    scan.azimuth_time_us.push_back(first_us + (632 * a * 400) / azimuths);
    scan.valid.push_back(a % 7 != 3);
    for (int b = 0; b < bins; ++b) scan.intensity.push_back(static_cast<std::uint8_t>(a * 3 + b));
  }
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  scan.range_resolution_m = 0.0438;
  scan.sensor = "CTS350-X";
  scan.name = std::to_string(first_us);
  return scan;
}

// Every field equal. `azimuth_tolerance_rad` > 0 compares the azimuths modulo a turn within it
// (a scan whose azimuths went through the encoder counts of the Oxford layout); `with_name`
// false leaves the name out (a bag names a scan by its first azimuth, a Boreas file by row 199).
inline void expectSameScan(const PolarScan& a, const PolarScan& b, const std::string& what,
                           double azimuth_tolerance_rad = 0, bool with_name = true) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.num_azimuths, b.num_azimuths);
  EXPECT_EQ(a.num_bins, b.num_bins);
  EXPECT_TRUE(a.intensity == b.intensity);
  if (azimuth_tolerance_rad > 0 && a.azimuth_rad.size() == b.azimuth_rad.size()) {
    for (std::size_t i = 0; i < a.azimuth_rad.size(); ++i)
      EXPECT_NEAR(std::remainder(a.azimuth_rad[i] - b.azimuth_rad[i], cfear::kTwoPi), 0,
                  azimuth_tolerance_rad)
          << "azimuth " << i;
  } else {
    EXPECT_EQ(a.azimuth_rad, b.azimuth_rad);
  }
  EXPECT_EQ(a.azimuth_time_us, b.azimuth_time_us);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.range_resolution_m, b.range_resolution_m);
  EXPECT_EQ(a.range_offset_m, b.range_offset_m);
  EXPECT_EQ(a.spin, b.spin);
  EXPECT_EQ(a.timestamp_us, b.timestamp_us);
  if (with_name) {
    EXPECT_EQ(a.name, b.name);
  }
  EXPECT_EQ(a.sensor, b.sensor);
}

// An error the tools can print as it is: one line, containing every `part`.
inline ::testing::AssertionResult isOneLineErrorWith(const std::string& message,
                                                     std::initializer_list<std::string> parts) {
  if (message == "no error") return ::testing::AssertionFailure() << "no error was thrown";
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "not one line: " << message;
  for (const std::string& part : parts)
    if (message.find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << part << "' is not in: " << message;
  return ::testing::AssertionSuccess() << message;
}

}  // namespace cfear::test
