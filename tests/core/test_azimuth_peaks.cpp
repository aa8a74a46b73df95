// azimuthPeaks (azimuth_peaks.h) on rows whose answer is known: a barrier's echo spread over
// 20 bins near the sensor and a weaker tree further out. The k-strongest filter keeps only
// barrier bins; the peaks keep one point of each echo.
#include <gtest/gtest.h>

#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"

namespace {

constexpr double kResolution = 0.0438;  // Oxford's CTS350-X, m per bin

cfear::PolarScan scanOfRows(int azimuths, int bins) {
  cfear::PolarScan scan;
  scan.num_azimuths = azimuths;
  scan.num_bins = bins;
  scan.range_resolution_m = kResolution;
  scan.intensity.assign(static_cast<std::size_t>(azimuths) * bins, 0);
  for (int a = 0; a < azimuths; ++a) {
    scan.azimuth_rad.push_back(cfear::kTwoPi * a / azimuths);
    scan.azimuth_time_us.push_back(1000 * a);
  }
  scan.valid.assign(azimuths, 1);
  scan.timestamp_us = cfear::midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

// An echo centred on `bin`: `peak` there, falling by 2 per bin to either side.
void echo(cfear::PolarScan& scan, int azimuth, int bin, int peak, int half_width) {
  for (int d = -half_width; d <= half_width; ++d) {
    std::uint8_t& v = scan.row(azimuth)[bin + d];
    v = static_cast<std::uint8_t>(std::max<int>(v, peak - 2 * std::abs(d)));
  }
}

TEST(AzimuthPeaks, KeepsOnePointPerEchoWhereTheKStrongestKeepOnlyTheNearest) {
  cfear::PolarScan scan = scanOfRows(4, 1200);
  const int barrier = 183, tree = 571;  // 8.0 m and 25.0 m
  for (int a = 0; a < 4; ++a) {
    echo(scan, a, barrier, 110, 10);  // 21 bins of 90..110
    echo(scan, a, tree, 85, 3);
  }
  cfear::RadarPoints bins;
  cfear::kStrongestPoints(scan, {12, 60, 2.5}, bins);
  ASSERT_EQ(bins.size(), 48u);
  for (const auto& p : bins) EXPECT_LT(std::hypot(p.x_m, p.y_m), 8.6);  // all on the barrier

  cfear::RadarPoints peaks;
  cfear::AzimuthPeakScratch scratch;
  cfear::azimuthPeaks(scan, {6, 60, 1.0, 2.5}, peaks, scratch);
  ASSERT_EQ(peaks.size(), 8u);
  for (int a = 0; a < 4; ++a) {  // nearest first, at the echoes' centres
    EXPECT_NEAR(std::hypot(peaks[2 * a].x_m, peaks[2 * a].y_m), kResolution * (barrier + 0.5),
                1e-4);
    EXPECT_NEAR(std::hypot(peaks[2 * a + 1].x_m, peaks[2 * a + 1].y_m), kResolution * (tree + 0.5),
                1e-4);
    EXPECT_EQ(peaks[2 * a + 1].intensity, 85.0f);
    EXPECT_FLOAT_EQ(peaks[2 * a].time_offset_s, static_cast<float>(scan.azimuthTimeOffset_s(a)));
  }
}

TEST(AzimuthPeaks, SeparationThresholdAndTheStrongestFirst) {
  cfear::PolarScan scan = scanOfRows(1, 1200);
  echo(scan, 0, 300, 100, 2);
  echo(scan, 0, 315, 120, 2);  // 0.66 m beyond: within 1 m, the stronger one is the peak
  echo(scan, 0, 700, 70, 2);
  echo(scan, 0, 900, 59, 2);  // below z_min
  echo(scan, 0, 40, 200, 2);  // nearer than 2.5 m
  cfear::RadarPoints peaks;
  cfear::AzimuthPeakScratch scratch;
  cfear::azimuthPeaks(scan, {6, 60, 1.0, 2.5}, peaks, scratch);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].intensity, 120.0f);
  EXPECT_EQ(peaks[1].intensity, 70.0f);
  // With no separation every bin is its own peak: the k-strongest bins; with one peak per
  // azimuth the strongest.
  cfear::azimuthPeaks(scan, {6, 60, 0.0, 2.5}, peaks, scratch);
  cfear::RadarPoints bins;
  cfear::kStrongestPoints(scan, {6, 60, 2.5}, bins);
  ASSERT_EQ(peaks.size(), bins.size());
  for (std::size_t i = 0; i < bins.size(); ++i) EXPECT_EQ(peaks[i].x_m, bins[i].x_m);
  cfear::azimuthPeaks(scan, {1, 60, 1.0, 2.5}, peaks, scratch);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].intensity, 120.0f);
}

TEST(AzimuthPeaks, OfEqualNeighboursTheNearestAndASaturatedRunIsOneEcho) {
  cfear::PolarScan scan = scanOfRows(1, 1200);
  for (int b = 200; b < 260; ++b) scan.row(0)[b] = 255;  // 2.6 m of saturation
  scan.row(0)[500] = 90;
  scan.row(0)[510] = 90;  // a plateau split by a gap, within 1 m: the nearer
  cfear::RadarPoints peaks;
  cfear::AzimuthPeakScratch scratch;
  cfear::azimuthPeaks(scan, {6, 60, 1.0, 2.5}, peaks, scratch);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(std::hypot(peaks[0].x_m, peaks[0].y_m), kResolution * 200.5, 1e-4);
  EXPECT_NEAR(std::hypot(peaks[1].x_m, peaks[1].y_m), kResolution * 500.5, 1e-4);
}

TEST(AzimuthPeaks, RefusesParametersOutsideTheirRange) {
  EXPECT_NO_THROW(cfear::validateAzimuthPeakParams({6, 60, 1.0, 2.5}));
  EXPECT_THROW(cfear::validateAzimuthPeakParams({0, 60, 1.0, 2.5}), cfear::Error);
  EXPECT_THROW(cfear::validateAzimuthPeakParams({6, std::nan(""), 1.0, 2.5}), cfear::Error);
  EXPECT_THROW(cfear::validateAzimuthPeakParams({6, 300, 1.0, 2.5}), cfear::Error);
  EXPECT_THROW(cfear::validateAzimuthPeakParams({6, 60, -1.0, 2.5}), cfear::Error);
  EXPECT_THROW(cfear::validateAzimuthPeakParams({6, 60, 1.0, INFINITY}), cfear::Error);
}

// The pre-scan reads 64 bins at a time and the rest of the row one by one: an echo exactly at
// z_min counts in both parts alike (the one-by-one tail once wanted more than z_min).
TEST(AzimuthPeaks, AnEchoAtExactlyZminCountsWhereverTheRowEnds) {
  const cfear::AzimuthPeakParams params;    // z_min 60, 1 m apart, from 2.5 m (bin 57)
  for (const int bins : {200, 190, 130}) {  // 57 + 64 = 121: the last bins are the tail
    cfear::PolarScan scan = scanOfRows(4, bins);
    for (int a = 0; a < 4; ++a) {
      scan.row(a)[70] = 60;        // in the first block of 64
      scan.row(a)[bins - 2] = 60;  // in the tail
    }
    cfear::RadarPoints points;
    cfear::AzimuthPeakScratch scratch;
    cfear::azimuthPeaks(scan, params, points, scratch);
    EXPECT_EQ(points.size(), 8u) << bins << " bins";
  }
}

}  // namespace
