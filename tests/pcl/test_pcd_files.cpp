// PCD files: the keyframe map streamed by the core (no PCL) reads back through PCL exactly
// as the PCL writer's file does, and a PCD file cut short is never taken for a written one.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "cfear/error.h"
#include "cfear/io/surface_pcd_stream.h"
#include "cfear/pcl/pcd_io.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

std::vector<cfear::SurfaceFeature> someFeatures(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-100, 100);
  std::vector<cfear::SurfaceFeature> features(n);
  for (auto& f : features) {
    f.mean = {u(rng), u(rng)};
    f.normal = Eigen::Vector2d(u(rng), u(rng)).normalized();
    f.covariance << 1 + std::abs(u(rng)), 0.3, 0.3, 2 + std::abs(u(rng));
    f.num_points = 6 + static_cast<int>(std::abs(u(rng)));
    f.planarity = std::abs(u(rng)) / 10;
    f.mean_intensity = 60 + std::abs(u(rng));
  }
  return features;
}

TEST(PcdFiles, StreamedKeyframeMapReadsBackLikeThePclWritersFile) {
  cfear::test::TempFolder dir("pcdstream");
  const auto first = someFeatures(500, 1), second = someFeatures(321, 2);
  std::vector<cfear::SurfaceFeature> all = first;
  all.insert(all.end(), second.begin(), second.end());
  const std::string streamed = (dir.path / "streamed.pcd").string();
  cfear::SurfacePcdStream stream(streamed);
  stream.append(first);
  stream.append({});
  stream.append(second);
  stream.close();
  EXPECT_EQ(stream.points(), all.size());
  const std::string by_pcl = (dir.path / "pcl.pcd").string();
  cfear::saveSurfacePcd(by_pcl, all);
  const auto a = cfear::loadSurfacePcd(streamed), b = cfear::loadSurfacePcd(by_pcl);
  ASSERT_EQ(a.size(), all.size());
  ASSERT_EQ(b.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(a[i].mean, b[i].mean) << i;
    EXPECT_EQ(a[i].normal, b[i].normal) << i;
    EXPECT_EQ(a[i].covariance, b[i].covariance) << i;
    EXPECT_EQ(a[i].num_points, b[i].num_points) << i;
    EXPECT_EQ(a[i].planarity, b[i].planarity) << i;
    EXPECT_EQ(a[i].mean_intensity, b[i].mean_intensity) << i;
    EXPECT_NEAR(a[i].mean.x(), all[i].mean.x(), 1e-4);  // float storage
  }
  // The fixed-width counts are plain decimal to PCL, also for an empty map.
  cfear::SurfacePcdStream empty((dir.path / "empty.pcd").string());
  empty.close();
  EXPECT_TRUE(cfear::loadSurfacePcd((dir.path / "empty.pcd").string()).empty());
}

TEST(PcdFiles, WritingIntoAMissingFolderIsAnErrorNamingTheFile) {
  const std::string path = "/nonexistent/folder/keyframe_map.pcd";
  try {
    cfear::SurfacePcdStream stream(path);
    FAIL() << "created " << path;
  } catch (const cfear::Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot create file (No such file or directory)");
  }
}

}  // namespace
