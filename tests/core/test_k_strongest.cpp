// The k-strongest filter (docs/method.md, step 1) on the 11 real Oxford scans, checked against
// a brute-force reference, and its points against the bins they come from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/k_strongest.h"
#include "test_data.h"

namespace {

using cfear::test::dataPath;

// The definition, written as plainly as possible: among bins at or beyond min_distance with
// intensity >= z_min, a stable sort by intensity (descending) keeps the nearer bin on ties.
std::set<std::pair<int, int>> bruteForce(const cfear::PolarScan& scan, int k, int z_min,
                                         double min_distance) {
  std::set<std::pair<int, int>> kept;
  for (int a = 0; a < scan.num_azimuths; ++a) {
    std::vector<int> candidates;
    for (int b = 0; b < scan.num_bins; ++b)
      if (scan.binRange_m(b) >= min_distance && scan.row(a)[b] >= z_min) candidates.push_back(b);
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](int x, int y) { return scan.row(a)[x] > scan.row(a)[y]; });
    for (int i = 0; i < std::min<int>(k, candidates.size()); ++i) kept.insert({a, candidates[i]});
  }
  return kept;
}

class RealOxfordScans : public ::testing::Test {
 protected:
  void SetUp() override {
    CFEAR_REQUIRE_DATA("oxford_tiny");
    sequence_ = cfear::openScanSequence(dataPath("oxford_tiny"));
  }
  std::unique_ptr<cfear::ScanSequence> sequence_;
};

TEST_F(RealOxfordScans, KeepsTheKStrongestBinsOfEveryAzimuth) {
  const cfear::KStrongestParams params;  // k = 12, z_min = 60, min_distance = 2.5 m
  double total = 0;
  for (std::size_t i = 0; i < sequence_->size(); ++i) {
    const auto scan = sequence_->read(i);
    const auto kept = cfear::kStrongestBins(scan, params);
    std::vector<int> per_azimuth(scan.num_azimuths, 0);
    std::set<std::pair<int, int>> got;
    for (const auto& kb : kept) {
      ++per_azimuth[kb.azimuth];
      ASSERT_GE(scan.row(kb.azimuth)[kb.bin], 60);
      ASSERT_GE(scan.binRange_m(kb.bin), 2.5);
      got.insert({kb.azimuth, kb.bin});
    }
    for (int n : per_azimuth) ASSERT_LE(n, 12);
    EXPECT_EQ(got, bruteForce(scan, 12, 60, 2.5)) << "scan " << scan.name;
    total += kept.size();
  }
  const double mean = total / sequence_->size();
  std::printf("mean filtered points per real Oxford scan (k=12, z_min=60): %.1f\n", mean);
  // docs/method.md: a typical Oxford scan keeps about 4,500-4,800 points.
  EXPECT_GT(mean, 4400);
  EXPECT_LT(mean, 4800);
}

TEST_F(RealOxfordScans, OtherParametersAlsoMatchTheReference) {
  const auto scan = sequence_->read(3);
  for (auto [k, z] : std::vector<std::pair<int, int>>{{1, 0}, {40, 60}, {5, 100}, {12, 255}}) {
    const auto kept = cfear::kStrongestBins(scan, {k, static_cast<double>(z), 2.5});
    std::set<std::pair<int, int>> got;
    for (const auto& kb : kept) got.insert({kb.azimuth, kb.bin});
    EXPECT_EQ(got, bruteForce(scan, k, z, 2.5)) << "k=" << k << " z_min=" << z;
  }
}

// Each kept bin as a point: x = r cos(theta), y = r sin(theta) at the bin centre's range
// res * (b + 0.5), the raw intensity, the azimuth's time relative to mid-sweep.
TEST_F(RealOxfordScans, PointsAreTheKeptBinsInCartesianForm) {
  const auto scan = sequence_->read(2);
  const auto bins = cfear::kStrongestBins(scan, {});
  cfear::RadarPoints points;
  cfear::kStrongestPoints(scan, {}, points);
  ASSERT_EQ(points.size(), bins.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = 0.0438 * (bins[i].bin + 0.5), theta = scan.azimuth_rad[bins[i].azimuth];
    ASSERT_NEAR(points[i].x_m, r * std::cos(theta), 1e-4) << i;
    ASSERT_NEAR(points[i].y_m, r * std::sin(theta), 1e-4) << i;
    ASSERT_EQ(points[i].intensity, scan.row(bins[i].azimuth)[bins[i].bin]);
    ASSERT_NEAR(points[i].time_offset_s,
                1e-6 * (scan.azimuth_time_us[bins[i].azimuth] - scan.timestamp_us), 1e-7);
  }
  // A sweep lasts 0.25 s: the offsets span it, centred on the scan timestamp.
  EXPECT_NEAR(points.front().time_offset_s, -0.125, 0.002);
  EXPECT_NEAR(points.back().time_offset_s, 0.125, 0.002);
}

}  // namespace
