// Sequence readers on the real files: layout detection, lazy reading, ground truth matched
// to scans, and the sign convention of Oxford's ground truth checked against the scans.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <unordered_map>

#include "cfear/angles.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/features/k_strongest.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::dataPath;

namespace {

TEST(OxfordSequence, ElevenRealScansWithGroundTruth) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const auto seq = cfear::openScanSequence(dataPath("oxford_tiny"));
  EXPECT_EQ(seq->kind(), cfear::DatasetKind::kOxford);
  ASSERT_EQ(seq->size(), 11u);
  EXPECT_EQ(seq->entry(0).name, "1547131046353776");
  EXPECT_EQ(seq->entry(10).name, "1547131048845472");
  ASSERT_TRUE(seq->groundTruth().has_value());
  ASSERT_EQ(seq->groundTruth()->size(), 11u);
  for (std::size_t i = 0; i < seq->size(); ++i) {
    const auto scan = seq->read(i);
    EXPECT_EQ(scan.azimuth_time_us.front(), seq->entry(i).name_stamp_us);
    // The ground truth is stamped at mid-sweep: the scan timestamp convention holds for
    // every real scan, not just by construction.
    EXPECT_EQ(scan.timestamp_us, (*seq->groundTruth())[i].timestamp_us) << "scan " << i;
  }
}

// Points of the k-strongest filter in the sensor frame (x = r cos(theta), y = r sin(theta)).
std::vector<Eigen::Vector2d> filteredPoints(const cfear::PolarScan& scan) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& kb : cfear::kStrongestBins(scan, {})) {
    const double r = scan.binRange_m(kb.bin);
    points.emplace_back(r * std::cos(scan.azimuth_rad[kb.azimuth]),
                        r * std::sin(scan.azimuth_rad[kb.azimuth]));
  }
  return points;
}

// Mean distance (capped at 2 m) from each moved point to the nearest target point, with a
// 1 m bucket grid.
double meanNearestDistance(const std::vector<Eigen::Vector2d>& target,
                           const std::vector<Eigen::Vector2d>& source, const Eigen::Matrix4d& T) {
  auto key = [](int ix, int iy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
           static_cast<std::uint32_t>(iy);
  };
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> grid;
  for (const auto& p : target) grid[key(std::floor(p.x()), std::floor(p.y()))].push_back(p);
  double sum = 0;
  for (const auto& p : source) {
    const Eigen::Vector2d q = T.topLeftCorner<2, 2>() * p + T.topRightCorner<2, 1>();
    double best = 2.0;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) {
        const auto it = grid.find(key(std::floor(q.x()) + dx, std::floor(q.y()) + dy));
        if (it == grid.end()) continue;
        for (const auto& t : it->second) best = std::min(best, (t - q).norm());
      }
    sum += best;
  }
  return sum / source.size();
}

// docs/datasets.md, "Ground truth": the sign convention checked on the 11 real frames. The relative
// motion T_{i-1}^-1 T_i must carry scan i's points onto scan i-1's; the inverse motion and a
// y-mirrored motion (x, -y, -yaw) must fit clearly worse.
TEST(OxfordSequence, GroundTruthSignConventionFitsTheScans) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const auto seq = cfear::openScanSequence(dataPath("oxford_tiny"));
  const auto& gt = *seq->groundTruth();
  double fit = 0, inverse = 0, mirrored = 0;
  auto prev = filteredPoints(seq->read(0));
  for (std::size_t i = 1; i < seq->size(); ++i) {
    const auto cur = filteredPoints(seq->read(i));
    const Eigen::Matrix4d rel = cfear::rigidInverse(gt[i - 1].pose) * gt[i].pose;
    const auto p = cfear::Se2::fromMatrix(rel);
    fit += meanNearestDistance(prev, cur, rel);
    inverse += meanNearestDistance(prev, cur, cfear::rigidInverse(rel));
    mirrored += meanNearestDistance(prev, cur, cfear::Se2{p.x_m, -p.y_m, -p.yaw_rad}.matrix());
    EXPECT_GT(p.x_m, 1.5) << "x is forward at 7-10 m/s";
    prev = cur;
  }
  fit /= 10, inverse /= 10, mirrored /= 10;
  std::printf("mean nearest-point distance: ground truth %.3f m, inverse %.3f m, mirrored %.3f m\n",
              fit, inverse, mirrored);
  EXPECT_LT(fit, 0.6 * inverse);
  EXPECT_LT(fit, mirrored);
}

TEST(BoreasSequence, FolderWithRas6FrameAndPoses) {
  CFEAR_REQUIRE_DATA("boreas_rt_frame/test_frame.png");
  cfear::test::TempFolder dir("boreas");
  fs::create_directories(dir.path / "radar");
  fs::create_directories(dir.path / "applanix");
  // Boreas names a scan by its middle azimuth (row 199); the shipper renamed this frame.
  const std::string stamp = "1733239501983835";
  fs::copy_file(dataPath("boreas_rt_frame/test_frame.png"), dir.path / "radar" / (stamp + ".png"));
  {
    std::ofstream poses(dir.path / "applanix" / "radar_poses.csv");
    poses << "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,"
             "angvel_z,angvel_y,angvel_x\n"
          << stamp << ",623422.85,4848820.47,153.98,0,0,0,3.1262,0.0318,0.2567,0,0,0\n";
  }
  const auto seq = cfear::openScanSequence(dir.str());
  EXPECT_EQ(seq->kind(), cfear::DatasetKind::kBoreas);
  ASSERT_EQ(seq->size(), 1u);
  const auto scan = seq->read(0);
  EXPECT_EQ(scan.azimuth_time_us[199], seq->entry(0).name_stamp_us);
  ASSERT_TRUE(seq->groundTruth().has_value());
  EXPECT_TRUE((*seq->groundTruth())[0].pose.isApprox(Eigen::Matrix4d::Identity(), 1e-12));

  // A scan without a pose row is an error naming the pose file and the scan.
  fs::copy_file(dataPath("boreas_rt_frame/test_frame.png"),
                dir.path / "radar" / "1733239502233835.png");
  try {
    cfear::openScanSequence(dir.str());
    FAIL() << "missing pose row accepted";
  } catch (const cfear::Error& e) {
    EXPECT_NE(
        std::string(e.what()).find("radar_poses.csv: no pose for radar scan 1733239502233835"),
        std::string::npos)
        << e.what();
  }
}

TEST(MulranSequence, RayCsvFolderAndPolarPng) {
  const std::string csv = "mulran_scan/1564718976161407002.csv";
  CFEAR_REQUIRE_DATA(csv);
  const auto seq = cfear::openScanSequence(dataPath("mulran_scan"));
  EXPECT_EQ(seq->kind(), cfear::DatasetKind::kMulran);
  ASSERT_EQ(seq->size(), 1u);
  const auto from_csv = seq->read(0);

  // The dataset's polar PNG stores the same sweep as range rows x azimuth columns.
  cfear::test::TempFolder dir("mulran");
  const fs::path polar = dir.path / "sensor_data" / "radar" / "polar";
  fs::create_directories(polar);
  cv::Mat image(3360, 400, CV_8UC1);
  for (int a = 0; a < 400; ++a)
    for (int b = 0; b < 3360; ++b) image.at<std::uint8_t>(b, a) = from_csv.row(a)[b];
  ASSERT_TRUE(cv::imwrite((polar / "1564718976161407002.png").string(), image));
  const auto png_seq = cfear::openScanSequence(dir.str());
  EXPECT_EQ(png_seq->kind(), cfear::DatasetKind::kMulran);
  const auto from_png = png_seq->read(0);
  EXPECT_EQ(from_png.intensity, from_csv.intensity);
  EXPECT_EQ(from_png.spin, cfear::SpinDirection::kCounterClockwise);
  // Named by the last azimuth (ns); azimuths spread over a nominal 0.25 s sweep.
  EXPECT_EQ(from_png.azimuth_time_us.back(), 1564718976161407);
  EXPECT_NEAR(from_png.sweepDuration_s(), 0.25, 1e-3);
  EXPECT_NEAR(from_png.azimuth_rad[399], cfear::kTwoPi, 1e-12);
}

TEST(DatasetDetection, RejectsFoldersThatAreNoDataset) {
  cfear::test::TempFolder dir("empty");
  EXPECT_THROW(cfear::detectDatasetKind(dir.str()), cfear::Error);
  EXPECT_THROW(cfear::detectDatasetKind(dir.str() + "/missing"), cfear::Error);
  EXPECT_THROW(cfear::datasetKindFromName("kitti"), cfear::Error);
  fs::create_directories(dir.path / "radar");
  std::ofstream(dir.path / "radar.timestamps").put('\n');
  // An Oxford layout without a single scan is an error, not an empty success.
  EXPECT_THROW(cfear::openScanSequence(dir.str()), cfear::Error);
}

}  // namespace
