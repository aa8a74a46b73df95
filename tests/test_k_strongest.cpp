// RadarKStrongestFilter on the 11 real Oxford scans: checked against a brute-force
// reference, and the PCL FilterIndices path against the direct PolarScan path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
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
  // cfear_method.md: a typical Oxford scan keeps about 4,500-4,800 points.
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

TEST_F(RealOxfordScans, PclPathEqualsDirectPath) {
  const auto scan = sequence_->read(0);
  pcl::PointCloud<cfear::PointRadar>::Ptr polar(new pcl::PointCloud<cfear::PointRadar>);
  cfear::polarScanToCloud(scan, *polar);
  ASSERT_TRUE(polar->isOrganized());
  ASSERT_EQ(polar->height, 400u);
  ASSERT_EQ(polar->width, 3768u);

  cfear::RadarKStrongestFilter<cfear::PointRadar> filter(/*extract_removed_indices=*/true);
  filter.setInputCloud(polar);
  pcl::Indices indices;
  filter.filter(indices);
  std::vector<int> direct;
  for (const auto& kb : cfear::kStrongestBins(scan, filter.getParams()))
    direct.push_back(kb.azimuth * 3768 + kb.bin);
  ASSERT_EQ(std::vector<int>(indices.begin(), indices.end()), direct);
  EXPECT_EQ(filter.getRemovedIndices()->size() + indices.size(), polar->size());

  // Direct path points: Cartesian position of the bin centre, raw intensity, azimuth time.
  pcl::PointCloud<cfear::PointRadar> points;
  filter.filterScan(scan, points);
  ASSERT_EQ(points.size(), indices.size());
  for (std::size_t i = 0; i < points.size(); i += 97) {
    const auto& p = points[i];
    const auto& q = (*polar)[indices[i]];
    EXPECT_FLOAT_EQ(p.x, q.x);
    EXPECT_FLOAT_EQ(p.y, q.y);
    EXPECT_EQ(p.z, 0.0f);
    EXPECT_EQ(p.intensity, q.intensity);
    EXPECT_FLOAT_EQ(p.time_offset_s,
                    static_cast<float>(scan.azimuthTimeOffset_s(indices[i] / 3768)));
  }
  EXPECT_EQ(points.header.stamp, static_cast<std::uint64_t>(scan.timestamp_us));

  // PCL conventions: negative = the complement; keep-organized keeps the grid with NaNs.
  filter.setNegative(true);
  pcl::Indices complement;
  filter.filter(complement);
  EXPECT_EQ(complement.size() + indices.size(), polar->size());
  filter.setNegative(false);
  filter.setKeepOrganized(true);
  pcl::PointCloud<cfear::PointRadar> organized;
  filter.filter(organized);
  EXPECT_EQ(organized.width, polar->width);
  EXPECT_EQ(organized.height, polar->height);
  const auto finite = std::count_if(organized.begin(), organized.end(),
                                    [](const cfear::PointRadar& p) { return std::isfinite(p.x); });
  EXPECT_EQ(static_cast<std::size_t>(finite), indices.size());
}

TEST_F(RealOxfordScans, WorksOnPclPointXYZI) {
  const auto scan = sequence_->read(5);
  pcl::PointCloud<cfear::PointRadar> polar;
  cfear::polarScanToCloud(scan, polar);
  pcl::PointCloud<pcl::PointXYZI>::Ptr xyzi(
      new pcl::PointCloud<pcl::PointXYZI>(polar.width, polar.height));
  for (std::size_t i = 0; i < polar.size(); ++i) {
    (*xyzi)[i].x = polar[i].x;
    (*xyzi)[i].y = polar[i].y;
    (*xyzi)[i].z = 0;
    (*xyzi)[i].intensity = polar[i].intensity;
  }
  cfear::RadarKStrongestFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(xyzi);
  pcl::PointCloud<pcl::PointXYZI> out;
  filter.filter(out);
  EXPECT_EQ(out.size(), cfear::kStrongestBins(scan, {}).size());
}

TEST(KStrongestKernel, TiesKeepTheNearerBinAndSubsetsOfIndicesAreHonoured) {
  // Two azimuths of ten bins of equal intensity: the three nearest usable bins win.
  pcl::PointCloud<cfear::PointRadar>::Ptr cloud(new pcl::PointCloud<cfear::PointRadar>(10, 2));
  for (int i = 0; i < 20; ++i) {
    auto& p = (*cloud)[i];
    p.x = 1.0f + i % 10;
    p.y = p.z = 0.0f;
    p.intensity = 80.0f;
  }
  (*cloud)[4].x = NAN;  // a non-finite point never counts
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setInputCloud(cloud);
  filter.setK(3);
  pcl::Indices kept;
  filter.filter(kept);  // bins 0 and 1 are closer than 2.5 m
  EXPECT_EQ(kept, (pcl::Indices{2, 3, 5, 12, 13, 14}));
  pcl::IndicesPtr subset(new pcl::Indices{6, 7, 8, 9});
  filter.setIndices(subset);
  filter.filter(kept);
  EXPECT_EQ(kept, (pcl::Indices{6, 7, 8}));
}

TEST(KStrongestKernel, UnorganizedInputGivesNothing) {
  pcl::PointCloud<cfear::PointRadar>::Ptr cloud(new pcl::PointCloud<cfear::PointRadar>);
  cloud->resize(5);
  cloud->width = 5;
  cloud->height = 1;
  cloud->is_dense = true;
  // A single row is organized in PCL's sense only when height > 1, so this is refused.
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setInputCloud(cloud);
  pcl::Indices kept;
  filter.filter(kept);
  EXPECT_TRUE(kept.empty());
}

}  // namespace
