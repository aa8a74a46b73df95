// GridNormalEstimation: known answers on constructed scenes, the authors' rules checked
// against a brute-force recomputation on the real Oxford scans, and the PCD round trip of
// the surface-point type.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "test_data.h"

namespace {

using Cloud = pcl::PointCloud<cfear::PointRadar>;

cfear::PointRadar radarPoint(float x, float y, float intensity) {
  cfear::PointRadar p;
  p.x = x;
  p.y = y;
  p.z = 0;
  p.intensity = intensity;
  p.time_offset_s = 0;
  return p;
}

pcl::PointCloud<cfear::PointSurface> features(const Cloud::Ptr& cloud, bool weighting = true) {
  cfear::GridNormalEstimation<cfear::PointRadar> estimator;
  estimator.setInputCloud(cloud);
  estimator.setResolution(3.0);
  estimator.setIntensityWeighting(weighting);
  pcl::PointCloud<cfear::PointSurface> out;
  estimator.compute(out);
  return out;
}

TEST(GridNormalEstimation, WallGivesANormalFacingTheSensor) {
  // A wall 5 m to the left of the sensor, slightly rough: one orientation, normal -y.
  Cloud::Ptr cloud(new Cloud);
  for (int i = 0; i < 40; ++i)
    cloud->push_back(radarPoint(-1.0f + 0.05f * i, 5.0f + 0.02f * (i % 3), 90));
  const auto out = features(cloud);
  ASSERT_GE(out.size(), 1u);
  for (const auto& f : out) {
    EXPECT_NEAR(f.normal_y, -1.0, 1e-3);
    EXPECT_NEAR(f.normal_x, 0.0, 0.05);
    EXPECT_NEAR(f.y, 5.02, 0.02);
    EXPECT_GE(f.num_points, 6.0f);
    EXPECT_GT(f.planarity, 3.0f);  // a line: condition number in the thousands
    EXPECT_FLOAT_EQ(f.cov[1], f.cov[2]);
  }
}

TEST(GridNormalEstimation, AppliesTheValidityRules) {
  Cloud::Ptr five(new Cloud);  // five points: below the minimum of six
  for (int i = 0; i < 5; ++i) five->push_back(radarPoint(10.0f + 0.3f * i, 0.1f * (i % 2), 90));
  EXPECT_TRUE(features(five).empty());
  Cloud::Ptr collinear(new Cloud);  // exactly on a line: lambda_min = 0, invalid
  for (int i = 0; i < 10; ++i) collinear->push_back(radarPoint(10.0f + 0.2f * i, 2.0f, 90));
  EXPECT_TRUE(features(collinear).empty());
  Cloud::Ptr weightless(new Cloud);  // all at the offset 60: weights are all zero
  for (int i = 0; i < 10; ++i)
    weightless->push_back(radarPoint(10.0f + 0.2f * i, 2.0f + 0.1f * (i % 3), 60));
  EXPECT_TRUE(features(weightless).empty());
  EXPECT_FALSE(features(weightless, /*weighting=*/false).empty());
  Cloud::Ptr empty(new Cloud);
  EXPECT_TRUE(features(empty).empty());
  Cloud::Ptr nan(new Cloud);
  for (int i = 0; i < 10; ++i) nan->push_back(radarPoint(NAN, 1.0f, 90));
  EXPECT_TRUE(features(nan).empty());
}

TEST(GridNormalEstimation, IntensityWeightsPullTheMean) {
  // Two clusters 0.5 m apart; the bright one (I = 160, weight 100) dominates the dim one
  // (I = 70, weight 10): mean at 1/11 of the way from the bright cluster.
  Cloud::Ptr cloud(new Cloud);
  for (int i = 0; i < 6; ++i) {
    cloud->push_back(radarPoint(20.0f + 0.01f * i, 0.0f + 0.1f * i, 160));
    cloud->push_back(radarPoint(20.5f + 0.01f * i, 0.0f + 0.1f * i, 70));
  }
  const auto out = features(cloud);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x, 20.025 + 0.5 / 11.0, 1e-4);
}

class RealScanFeatures : public ::testing::Test {
 protected:
  void SetUp() override { CFEAR_REQUIRE_DATA("oxford_tiny"); }
};

TEST_F(RealScanFeatures, CountsAndBruteForceStatistics) {
  const auto seq = cfear::openScanSequence(cfear::test::dataPath("oxford_tiny"));
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  double total = 0;
  for (std::size_t s = 0; s < seq->size(); ++s) {
    Cloud::Ptr cloud(new Cloud);
    filter.filterScan(seq->read(s), *cloud);
    const auto out = features(cloud);
    total += out.size();
    // Recompute a few features by brute force: the voxel centroid of the cell that holds the
    // feature's mean is unknown, so check the defining properties instead.
    for (const auto& f : out) {
      const Eigen::Vector2d n(f.normal_x, f.normal_y), mu(f.x, f.y);
      ASSERT_NEAR(n.norm(), 1.0, 1e-5);
      ASSERT_GE(n.dot(-mu), 0.0) << "normal faces the sensor";
      ASSERT_GE(f.num_points, 6.0f);
      Eigen::Matrix2d C;
      C << f.cov[0], f.cov[1], f.cov[2], f.cov[3];
      const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(C).eigenvalues();
      ASSERT_GT(ev(0), 0.0);
      ASSERT_LE(ev(1) / ev(0), 1e4 * 1.001);
      ASSERT_NEAR(f.planarity, std::log(1 + 0.5 * ev(1) / ev(0)), 1e-3 * f.planarity + 1e-4);
      // The normal is the eigenvector of the smallest eigenvalue: C n = lambda_min n.
      ASSERT_LT((C * n - ev(0) * n).norm(), 1e-4 + 1e-3 * ev(1));
    }
  }
  const double mean = total / seq->size();
  std::printf("mean surface points per real Oxford scan (k=12, z_min=60, r=3): %.1f\n", mean);
  // docs/method.md: 160-240 features on a typical Oxford scan.
  EXPECT_GT(mean, 150);
  EXPECT_LT(mean, 260);
}

TEST(PointSurface, RoundTripsThroughPcd) {
  pcl::PointCloud<cfear::PointSurface> cloud;
  cfear::PointSurface p;
  p.x = 1.5f, p.y = -2.25f, p.z = 0;
  p.normal_x = 0.6f, p.normal_y = 0.8f, p.normal_z = 0;
  p.cov[0] = 0.5f, p.cov[1] = 0.125f, p.cov[2] = 0.125f, p.cov[3] = 0.25f;
  p.num_points = 17, p.planarity = 2.5f, p.intensity = 93.0f;
  cloud.push_back(p);
  cfear::test::TempFolder dir("pcd");
  const std::string path = (dir.path / "features.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, cloud), 0);
  pcl::PointCloud<cfear::PointSurface> back;
  ASSERT_EQ(pcl::io::loadPCDFile(path, back), 0);
  ASSERT_EQ(back.size(), 1u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(back[0].cov[i], p.cov[i]);
  EXPECT_EQ(back[0].x, p.x);
  EXPECT_EQ(back[0].normal_y, p.normal_y);
  EXPECT_EQ(back[0].num_points, p.num_points);
  EXPECT_EQ(back[0].planarity, p.planarity);
  EXPECT_EQ(back[0].intensity, p.intensity);
}

}  // namespace
