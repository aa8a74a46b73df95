// PCD files: the keyframe map streamed by the core (no PCL) reads back through PCL exactly
// as the PCL writer's file does, and a PCD file cut short is never taken for a written one.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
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

namespace {
std::string loadError(const std::string& path) {
  try {
    cfear::loadSurfacePcd(path);
  } catch (const cfear::Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

// PCL's reader crashed (a segmentation fault) on the first of these; each is now one error.
TEST(PcdFiles, FilesThatAreNotWholePcdFilesAreRefusedBeforePclReadsThem) {
  cfear::test::TempFolder dir("pcdbad");
  const std::string path = (dir.path / "keyframe_map.pcd").string();
  std::ofstream(path) << "garbage\n";
  EXPECT_EQ(loadError(path), path + ": not a PCD file (unknown header line 'garbage')");
  std::ofstream(path) << "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 5\n"
                         "HEIGHT 1\nPOINTS 5\nDATA binary\nabc";
  EXPECT_EQ(loadError(path), path +
                                 ": PCD file incomplete (disk full?): 3 bytes of "
                                 "binary data for 5 points");
  std::ofstream(path) << "VERSION 0.7\nFIELDS x y\nSIZE 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n";
  EXPECT_EQ(loadError(path),
            path + ": not a PCD file (FIELDS, SIZE, TYPE and COUNT do not name the same fields)");
  EXPECT_EQ(loadError(path + ".missing"), path + ".missing: PCD file not found or not readable");
  // binary_compressed: PCL allocated the 4 GB the header claims (18.7 s, 4.27 GB) before it
  // found the data damaged. The sizes are checked against the file and the layout first.
  const std::string header =
      "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 5\nHEIGHT 1\nPOINTS 5\n"
      "DATA binary_compressed\n";
  const auto compressed = [&](std::uint32_t packed, std::uint32_t unpacked, std::size_t bytes) {
    std::ofstream out(path, std::ios::binary);
    out << header;
    for (const std::uint32_t v : {packed, unpacked})
      for (int b = 0; b < 4; ++b) out.put(static_cast<char>((v >> (8 * b)) & 0xff));
    out << std::string(bytes, '\x01');
  };
  compressed(20, 4000000000u, 20);
  EXPECT_EQ(loadError(path), path +
                                 ": not a PCD file (its compressed data claims 4000000000 "
                                 "bytes for 5 points of 8 bytes)");
  compressed(4000000000u, 40, 20);
  EXPECT_NE(loadError(path).find("PCD file incomplete"), std::string::npos) << loadError(path);
  EXPECT_EQ(loadError(dir.path.string()),
            dir.path.string() + ": not a PCD file: a folder, device or pipe");
}
