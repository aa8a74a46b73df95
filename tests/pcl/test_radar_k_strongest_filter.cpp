// RadarKStrongestFilter, the PCL FilterIndices face of the k-strongest kernel: on a real Oxford
// scan its indices and points equal the core's direct path, it honours PCL's conventions
// (negative, keep-organized, removed indices, indices subsets), works on pcl::PointXYZI, and
// refuses an unorganized cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "test_data.h"

namespace {

using cfear::test::dataPath;

class RealOxfordScans : public ::testing::Test {
 protected:
  void SetUp() override {
    CFEAR_REQUIRE_DATA("oxford_tiny");
    sequence_ = cfear::openScanSequence(dataPath("oxford_tiny"));
  }
  std::unique_ptr<cfear::ScanSequence> sequence_;
};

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

TEST(RadarKStrongestFilter, TiesKeepTheNearerBinAndSubsetsOfIndicesAreHonoured) {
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

TEST(RadarKStrongestFilter, UnorganizedInputGivesNothing) {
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
