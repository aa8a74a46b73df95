// cfear_convert end to end: real Oxford scans to PCD files that PCL reads back, with the
// ground truth as a trajectory, and the simulated demo drive.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/k_strongest.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/pcd_io.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::dataPath;

namespace {

int runTool(const std::string& arguments) {
  return cfear::test::runTool("cfear_convert", arguments).code;
}

TEST(ConvertTool, RealOxfordSequenceToPcd) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("convert");
  const fs::path out = dir.path / "pcd";
  ASSERT_EQ(runTool(dataPath("oxford_tiny") + " " + out.string()), 0);
  const auto seq = cfear::openScanSequence(dataPath("oxford_tiny"));
  for (std::size_t i = 0; i < seq->size(); ++i) {
    const fs::path pcd = out / (seq->entry(i).name + ".pcd");
    ASSERT_TRUE(fs::exists(pcd)) << pcd;
    // Any PCL program reads it: the fields are declared in the header.
    pcl::PCLPointCloud2 blob;
    ASSERT_EQ(pcl::io::loadPCDFile(pcd.string(), blob), 0);
    std::vector<std::string> names;
    for (const auto& f : blob.fields) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "intensity", "time_offset_s"}));
    pcl::PointCloud<cfear::PointRadar> cloud;
    cfear::loadPcd(pcd.string(), cloud);
    EXPECT_EQ(cloud.size(), cfear::kStrongestBins(seq->read(i), {}).size());
  }
  const auto gt =
      cfear::readTrajectory((out / "ground_truth.tum").string(), cfear::TrajectoryFormat::kTum);
  ASSERT_EQ(gt.size(), 11u);
  EXPECT_EQ(gt[1].timestamp_us, 1547131046732448);
  EXPECT_NEAR(gt[1].pose(0, 3), 2.402550, 1e-9);
  EXPECT_EQ(cfear::readTrajectory((out / "ground_truth_kitti.txt").string(),
                                  cfear::TrajectoryFormat::kKitti)
                .size(),
            11u);
  // Nothing temporary is left behind.
  for (const auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
}

// RADIATE names its scans by frame number (Navtech_Polar/000001.png) and keeps their times in
// Navtech_Polar.txt: the PCDs are named by that time, in microseconds as Oxford's and Boreas'
// are, so they sort in time and keep it (issue 25: they were 000001.pcd, the time lost).
TEST(ConvertTool, RadiatePcdsAreNamedByTheirFrameTime) {
  CFEAR_REQUIRE_DATA("radiate_tiny_foggy");
  cfear::test::TempFolder dir("convertradiate");
  const fs::path out = dir.path / "pcd";
  ASSERT_EQ(runTool(dataPath("radiate_tiny_foggy") + " " + out.string() + " --limit 3 --quiet"), 0);
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(out))
    if (f.path().extension() == ".pcd") names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  // Navtech_Polar.txt: "Frame: 000001 Time: 1574859771.744660272", 000002 ...977525228,
  // 000003 1574859772.213924306.
  EXPECT_EQ(names, (std::vector<std::string>{"1574859771744660.pcd", "1574859771977525.pcd",
                                             "1574859772213924.pcd"}));
  pcl::PointCloud<cfear::PointRadar> cloud;
  cfear::loadPcd((out / names[0]).string(), cloud);
  const auto seq = cfear::openScanSequence(dataPath("radiate_tiny_foggy"));
  EXPECT_EQ(cloud.size(), cfear::kStrongestBins(seq->read(0), {}).size());
}

TEST(ConvertTool, DenseScanIsAnOrganizedPolarCloud) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("dense");
  const fs::path out = dir.path / "pcd";
  ASSERT_EQ(runTool(dataPath("oxford_tiny") + " " + out.string() + " --dense --limit 1"), 0);
  pcl::PointCloud<cfear::PointRadar> cloud;
  cfear::loadPcd((out / "1547131046353776.pcd").string(), cloud);
  EXPECT_EQ(cloud.height, 400u);
  EXPECT_EQ(cloud.width, 3768u);
  // The real scan's brightest bin (136) survives the round trip.
  float max_intensity = 0;
  for (const auto& p : cloud) max_intensity = std::max(max_intensity, p.intensity);
  EXPECT_EQ(max_intensity, 136.0f);
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()),
            4);  // 1 pcd + 2 gt + the manifest
  EXPECT_TRUE(fs::exists(out / ".cfear_files"));
}

// RADIATE's 18 foggy scans: one PCD per frame, named by frame number, no ground truth; the
// points reach at most 100 m (576 bins of 0.173611 m) and carry the azimuth time offsets of a
// 0.25 s sweep stamped mid-sweep.
TEST(ConvertTool, RealRadiateSequenceToPcd) {
  CFEAR_REQUIRE_DATA("radiate_tiny_foggy");
  cfear::test::TempFolder dir("convert_radiate");
  const fs::path out = dir.path / "pcd";
  const auto r = cfear::test::runTool(
      "cfear_convert", dataPath("radiate_tiny_foggy") + " " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("18 radiate scans"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "ground_truth.tum"));
  const auto seq = cfear::openScanSequence(dataPath("radiate_tiny_foggy"));
  ASSERT_EQ(seq->size(), 18u);
  for (std::size_t i = 0; i < seq->size(); ++i) {
    pcl::PointCloud<cfear::PointRadar> cloud;
    // Named by the frame time (RadiatePcdsAreNamedByTheirFrameTime), not the frame number.
    cfear::loadPcd((out / (std::to_string(seq->entry(i).name_stamp_us) + ".pcd")).string(), cloud);
    ASSERT_EQ(cloud.size(), cfear::kStrongestBins(seq->read(i), {}).size()) << i;
    float max_range_m = 0, min_offset_s = 1, max_offset_s = -1;
    for (const auto& p : cloud) {
      max_range_m = std::max(max_range_m, std::hypot(p.x, p.y));
      min_offset_s = std::min(min_offset_s, p.time_offset_s);
      max_offset_s = std::max(max_offset_s, p.time_offset_s);
    }
    EXPECT_LT(max_range_m, 100.0f);
    EXPECT_GE(min_offset_s, -0.125f);
    EXPECT_LE(max_offset_s, 0.125f);
  }
}

TEST(ConvertTool, SimulatedDemoSequence) {
  cfear::test::TempFolder dir("simulated");
  const fs::path out = dir.path / "demo";
  ASSERT_EQ(runTool("--simulate urban --length-m 100 " + out.string()), 0);
  const auto gt =
      cfear::readTrajectory((out / "ground_truth.tum").string(), cfear::TrajectoryFormat::kTum);
  ASSERT_GT(gt.size(), 10u);
  // The drive is 100 m long; the last scan is taken within one sweep of its end.
  EXPECT_NEAR(cfear::pathLength_m(gt), 100.0, 4.0);
  std::size_t pcds = 0;
  for (const auto& e : fs::directory_iterator(out)) pcds += e.path().extension() == ".pcd";
  EXPECT_EQ(pcds, gt.size());
}

}  // namespace
