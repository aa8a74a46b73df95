// Decoding single real scan files: every fact asserted here was checked by decoding the
// files (../shared/data/README.md); and what a scan may hold, field by field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "cfear/angles.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "test_data.h"

namespace {

using cfear::test::dataPath;

int encoderOf(double azimuth_rad) {
  return static_cast<int>(std::lround(azimuth_rad / (cfear::kTwoPi)*5600));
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
  EXPECT_NEAR(scan.azimuth_rad[0] * 180 / cfear::kPi, std::stod(deg), 1e-3);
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
  scan.timestamp_us = 15;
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

// A sweep of 400 azimuths, as the readers make it: angles 2 pi (a + 0.5) / 400, 625 us apart.
cfear::PolarScan sweep() {
  cfear::PolarScan scan;
  scan.num_azimuths = 400;
  scan.num_bins = 100;
  scan.intensity.assign(400 * 100, 0);
  for (int a = 0; a < 400; ++a) {
    scan.azimuth_rad.push_back(cfear::kTwoPi * (a + 0.5) / 400);
    scan.azimuth_time_us.push_back(1'547'131'046'000'000 + 625 * a);
  }
  scan.valid.assign(400, 1);
  scan.range_resolution_m = 0.0438;
  scan.timestamp_us = cfear::midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

std::string refusal(const cfear::PolarScan& scan) {
  return cfear::test::errorOf([&] { cfear::validatePolarScan(scan, "scan"); });
}

// What a scan from Python or a C++ caller may hold (every field is checked, not only the
// sizes): each of these reached the k-strongest kernel as a NaN-to-int cast, a signed
// overflow or a plausible wrong motion (x = -0.97 m where the truth was 19.16 m).
TEST(PolarScanValidation, RefusesEveryFieldOutsideWhatASweepCanBe) {
  EXPECT_EQ(refusal(sweep()), "no error");
  const auto with = [](auto change) {
    cfear::PolarScan s = sweep();
    change(s);
    return refusal(s);
  };
  EXPECT_NE(with([](auto& s) { s.range_offset_m = NAN; }).find("range offset"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.range_offset_m = 1e9; }).find("range offset"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.range_resolution_m = 1e308; }).find("range resolution"),
            std::string::npos);
  // fuzz_polar_scan's finding: a resolution of 1e-300 m made the azimuth peaks' gap in bins
  // overflow an int (UBSan).
  EXPECT_NE(with([](auto& s) { s.range_resolution_m = 1e-300; }).find("range resolution"),
            std::string::npos);
  // The scan's own stamp: in seconds, or at the int64 limit, it lies outside its sweep.
  EXPECT_NE(with([](auto& s) { s.timestamp_us /= 1'000'000; }).find("outside its sweep"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) { s.timestamp_us = INT64_MAX; }).find("outside its sweep"),
            std::string::npos);
  // Degrees for radians, rows shuffled, one turn as [0, 1), half a turn.
  EXPECT_NE(with([](auto& s) {
              for (double& a : s.azimuth_rad) a *= 180 / cfear::kPi;
            }).find("outside [0, 2pi]"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) {
              std::swap(s.azimuth_rad[10], s.azimuth_rad[200]);
            }).find("do not increase at row"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) {
              for (double& a : s.azimuth_rad) a /= cfear::kTwoPi;
            }).find("cover"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) {
              for (int a = 200; a < 400; ++a) s.azimuth_rad[a] = s.azimuth_rad[199] + 1e-4 * a;
            }).find("cover"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) { s.azimuth_rad[100] = s.azimuth_rad[99]; }).find("do not increase"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) {
              const double k =
                  (cfear::kTwoPi - 0.3) / (cfear::kTwoPi);  // 0.3 rad missing at row 100
              for (int a = 0; a < 400; ++a)
                s.azimuth_rad[a] = s.azimuth_rad[a] * k + 0.3 * (a >= 100);
            }).find("jump"),
            std::string::npos);
  // Allowed: a sweep that starts anywhere and wraps once past 2 pi (the encoder's zero is
  // not the first row), and the MulRan reader's last angle of exactly 2 pi.
  EXPECT_EQ(with([](auto& s) {
              std::rotate(s.azimuth_rad.begin(), s.azimuth_rad.begin() + 123, s.azimuth_rad.end());
            }),
            "no error");
  EXPECT_EQ(with([](auto& s) {
              for (int a = 0; a < 400; ++a) s.azimuth_rad[a] = cfear::kTwoPi * (a + 1) / 400;
            }),
            "no error");
  // Two wraps: rows from two sweeps.
  EXPECT_NE(with([](auto& s) {
              for (int a = 0; a < 400; ++a)
                s.azimuth_rad[a] = std::fmod(4 * cfear::kPi * (a + 0.5) / 400, cfear::kTwoPi);
            }).find("more than once"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) { s.num_bins = 1 << 20; }).find("over the limit"), std::string::npos);
}

// The k-strongest filter and the azimuth peaks check their scan and their parameters
// themselves: a NaN minimum distance or a threshold above 255 went through a float-to-int
// cast (UBSan: polar_scan.cpp, k_strongest.cpp) and a threshold of 1e10 kept every bin.
TEST(PolarScanValidation, TheKernelsRefuseBadScansAndParameters) {
  cfear::PolarScan scan = sweep();
  for (int a = 0; a < 400; ++a) scan.row(a)[80] = 200;  // at 3.5 m, beyond min_distance_m
  cfear::RadarPoints points;
  cfear::kStrongestPoints(scan, {}, points);
  EXPECT_EQ(points.size(), 400u);
  const auto keptWith = [&](const cfear::KStrongestParams& p) {
    return cfear::test::errorOf([&] { cfear::kStrongestPoints(scan, p, points); });
  };
  cfear::KStrongestParams p;
  p.min_distance_m = NAN;
  EXPECT_NE(keptWith(p).find("min_distance_m"), std::string::npos);
  p = {};
  p.z_min = 1e10;
  EXPECT_NE(keptWith(p).find("z_min"), std::string::npos);
  p.z_min = INFINITY;
  EXPECT_NE(keptWith(p).find("z_min"), std::string::npos);
  p = {};
  p.k = 0;
  EXPECT_NE(keptWith(p).find("k must"), std::string::npos);
  scan.range_offset_m = NAN;
  EXPECT_NE(keptWith({}).find("range offset"), std::string::npos);
  EXPECT_THROW(cfear::kStrongestBins(scan, {}), cfear::Error);
  cfear::AzimuthPeakScratch scratch;
  EXPECT_THROW(cfear::azimuthPeaks(scan, {}, points, scratch), cfear::Error);
}

}  // namespace
