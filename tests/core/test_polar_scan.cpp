// Decoding single real scan files: every fact asserted here was checked by decoding the
// files (../shared/data/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "test_data.h"

namespace {

using cfear::test::dataPath;

int encoderOf(double azimuth_rad) {
  return static_cast<int>(std::lround(azimuth_rad / (2 * M_PI) * 5600));
}

TEST(OxfordScanFile, MatchesDecodedFacts) {
  CFEAR_REQUIRE_DATA("oxford_tiny/radar/1547131046353776.png");
  const auto scan = cfear::decodeOxfordScan(dataPath("oxford_tiny/radar/1547131046353776.png"));
  EXPECT_EQ(scan.num_azimuths, 400);
  EXPECT_EQ(scan.num_bins, 3768);
  EXPECT_EQ(scan.azimuth_time_us[0], 1547131046353776);
  EXPECT_EQ(scan.azimuth_time_us[199], 1547131046476291);
  EXPECT_EQ(scan.azimuth_time_us[399], 1547131046606292);
  for (int a = 0; a < 400; ++a) {
    ASSERT_EQ(encoderOf(scan.azimuth_rad[a]), 13 + 14 * a) << "azimuth " << a;
    ASSERT_EQ(scan.valid[a], 1) << "azimuth " << a;
  }
  int max_intensity = 0;
  for (auto v : scan.intensity) max_intensity = std::max<int>(max_intensity, v);
  EXPECT_EQ(max_intensity, 136);
  EXPECT_DOUBLE_EQ(scan.range_resolution_m, 0.0438);
  EXPECT_EQ(scan.spin, cfear::SpinDirection::kClockwise);
  EXPECT_EQ(scan.name, "1547131046353776");
  // Scan timestamp convention: mid-sweep, which is exactly Oxford's ground-truth
  // source_timestamp for this scan (row 129 of gt/radar_odometry.csv).
  EXPECT_EQ(scan.timestamp_us, 1547131046480034);
  EXPECT_NEAR(scan.sweepDuration_s(), 0.2531, 0.001);
  EXPECT_NEAR(scan.azimuthTimeOffset_s(0), -0.126258, 1e-6);
}

TEST(OxfordScanFile, RangeOfBins) {
  cfear::PolarScan scan;
  scan.num_bins = 3768;
  scan.range_resolution_m = 0.0438;
  EXPECT_DOUBLE_EQ(scan.binRange_m(0), 0.0219);
  // min_distance 2.5 m: bin 57 has its centre at 2.5185 m, bin 56 at 2.4747 m.
  EXPECT_EQ(scan.firstBinAtRange(2.5), 57);
  EXPECT_EQ(scan.firstBinAtRange(0.0), 0);
  EXPECT_EQ(scan.firstBinAtRange(1e6), 3768);
}

TEST(BoreasRtScanFile, MatchesDecodedFacts) {
  CFEAR_REQUIRE_DATA("boreas_rt_frame/test_frame.png");
  const auto scan = cfear::decodeBoreasScan(dataPath("boreas_rt_frame/test_frame.png"));
  EXPECT_EQ(scan.num_azimuths, 400);
  EXPECT_EQ(scan.num_bins, 6848);
  EXPECT_EQ(scan.sensor, "RAS6");
  EXPECT_DOUBLE_EQ(scan.range_resolution_m, 0.04381);
  EXPECT_DOUBLE_EQ(scan.range_offset_m, -0.31);
  EXPECT_EQ(scan.azimuth_time_us[0], 1733239501859565);
  EXPECT_EQ(scan.azimuth_time_us[199], 1733239501983835);
  EXPECT_EQ(scan.azimuth_time_us[399], 1733239502108668);
  for (int a = 0; a < 400; ++a) ASSERT_EQ(encoderOf(scan.azimuth_rad[a]), 7 + 14 * a);
  // Byte 10 is a chirp flag in RAS6 data, not a validity flag: every row counts as measured.
  for (auto v : scan.valid) ASSERT_EQ(v, 1);
}

TEST(MulranRayCsv, MatchesDecodedFacts) {
  const std::string path = "mulran_scan/1564718976161407002.csv";
  CFEAR_REQUIRE_DATA(path);
  const auto scan = cfear::readMulranRayCsv(dataPath(path));
  EXPECT_EQ(scan.num_azimuths, 400);
  EXPECT_EQ(scan.num_bins, 3360);
  EXPECT_EQ(scan.sensor, "CIR204-H");
  EXPECT_DOUBLE_EQ(scan.range_resolution_m, 0.0595238);
  EXPECT_EQ(scan.spin, cfear::SpinDirection::kCounterClockwise);
  EXPECT_EQ(scan.azimuth_time_us[0], 1564718975911638);  // 1564718975911638410 ns
  EXPECT_EQ(encoderOf(scan.azimuth_rad[0]), 9);
  // The file's own angle column (degrees) agrees with the encoder-derived angle, and the
  // intensities are the file's, bin for bin, on the first line.
  std::ifstream in(dataPath(path));
  std::string line;
  std::getline(in, line);
  std::stringstream fields(line);
  std::string t, deg, enc, counter, value;
  std::getline(fields, t, ',');
  std::getline(fields, deg, ',');
  std::getline(fields, enc, ',');
  std::getline(fields, counter, ',');
  EXPECT_NEAR(scan.azimuth_rad[0] * 180 / M_PI, std::stod(deg), 1e-3);
  for (int b = 0; b < 3360 && std::getline(fields, value, ','); ++b)
    ASSERT_EQ(scan.row(0)[b], std::stoi(value)) << "bin " << b;
  for (int a = 1; a < 400; ++a) ASSERT_GT(scan.azimuth_time_us[a], scan.azimuth_time_us[a - 1]);
  // The file is named by the end of the sweep: about 250 ms after the first azimuth.
  EXPECT_NEAR((1564718976161407002LL / 1000 - scan.azimuth_time_us[0]) * 1e-6, 0.25, 0.002);
}

TEST(PolarScanValidation, RejectsInconsistentScans) {
  cfear::PolarScan scan;
  EXPECT_THROW(cfear::validatePolarScan(scan, "x"), cfear::Error);
  scan.num_azimuths = 2;
  scan.num_bins = 3;
  scan.intensity.assign(6, 0);
  scan.azimuth_rad = {0.0, 1.0};
  scan.azimuth_time_us = {10, 10};
  scan.valid = {1, 1};
  scan.range_resolution_m = 0.1;
  try {
    cfear::validatePolarScan(scan, "scan.png");
    FAIL() << "duplicate azimuth timestamps accepted";
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find("scan.png: azimuth timestamps not strictly increasing"),
              std::string::npos)
        << e.what();
  }
  scan.azimuth_time_us = {10, 20};
  EXPECT_NO_THROW(cfear::validatePolarScan(scan, "x"));
  scan.azimuth_rad[1] = NAN;
  EXPECT_THROW(cfear::validatePolarScan(scan, "x"), cfear::Error);
}

}  // namespace
