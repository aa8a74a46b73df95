// A bag does not say which radar recorded it: BagOptions::sensor (cfear_odometry --dataset NAME
// on a bag) reads its scans as that dataset's reader reads its files. Real Boreas (RAS6) and
// MulRan scans, written to a ROS 2 bag, read back with that dataset's resolution, offset, spin
// and sensor, and the sequence is then that dataset (so presets follow it); without it they
// read as an Oxford CTS350-X, which the test shows is another scan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/datasets/bag_writer.h"
#include "cfear/datasets/dataset_constants.h"
#include "ros_bag_test_util.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using cfear::test::dataPath;

// Every field the bag carries, as the folder's reader gave it, but the name (a bag names a scan
// by its first azimuth, as Oxford does) and the azimuths, which agree modulo a turn to the
// encoder's rounding.
void expectReadAsTheFolder(const cfear::PolarScan& bag, const cfear::PolarScan& folder) {
  cfear::test::expectSameScan(bag, folder, "bag against folder", 1e-12, /*with_name=*/false);
}

TEST(BagSensor, BoreasRas6ScanReadsAsTheBoreasReader) {
  CFEAR_REQUIRE_DATA("boreas_rt_frame/test_frame.png");
  cfear::test::TempFolder dir("bag_boreas");
  fs::create_directories(dir.path / "radar");
  fs::create_directories(dir.path / "applanix");
  const std::string stamp = "1733239501983835";  // row 199, Boreas' name for the scan
  fs::copy_file(dataPath("boreas_rt_frame/test_frame.png"), dir.path / "radar" / (stamp + ".png"));
  std::ofstream(dir.path / "applanix" / "radar_poses.csv")
      << "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,"
         "angvel_z,angvel_y,angvel_x\n"
      << stamp << ",623422.85,4848820.47,153.98,0,0,0,3.1262,0.0318,0.2567,0,0,0\n";
  const auto folder = cfear::openScanSequence(dir.str());
  const fs::path bag = dir.path / "boreas.db3";
  cfear::writeRos2Bag(bag.string(), *folder);

  // One scan and one pose: the bag's ground truth, interpolated at mid-sweep, has no span to
  // interpolate in (Boreas stamps its poses at azimuth 199), so it is left out here.
  cfear::BagOptions options;
  options.load_ground_truth = false;
  options.sensor = cfear::DatasetKind::kBoreas;
  const auto as_boreas = cfear::openBag(bag.string(), options);
  EXPECT_EQ(as_boreas->kind(), cfear::DatasetKind::kBoreas);
  const cfear::PolarScan scan = as_boreas->read(0);
  expectReadAsTheFolder(scan, folder->read(0));
  EXPECT_EQ(scan.sensor, "RAS6");
  EXPECT_EQ(scan.range_resolution_m, cfear::kBoreasNewResolution_m);
  EXPECT_EQ(scan.range_offset_m, cfear::kBoreasRangeOffset_m);

  // Read as the default, an Oxford CTS350-X, the same image is another scan: that is why a
  // Boreas bag needs its sensor named.
  cfear::BagOptions defaults;
  defaults.load_ground_truth = false;
  const auto as_default = cfear::openBag(bag.string(), defaults);
  EXPECT_EQ(as_default->kind(), cfear::DatasetKind::kBag);
  EXPECT_EQ(as_default->read(0).range_resolution_m, cfear::kOxfordResolution_m);
  // An explicit resolution wins over the sensor's.
  options.range_resolution_m = 0.05;
  EXPECT_EQ(cfear::openBag(bag.string(), options)->read(0).range_resolution_m, 0.05);
}

TEST(BagSensor, MulranScanReadsAsTheMulranReader) {
  CFEAR_REQUIRE_DATA("mulran_scan/1564718976161407002.csv");
  cfear::test::TempFolder dir("bag_mulran");
  const auto folder = cfear::openScanSequence(dataPath("mulran_scan"));
  const fs::path bag = dir.path / "mulran.db3";
  cfear::writeRos2Bag(bag.string(), *folder);
  cfear::BagOptions options;
  options.sensor = cfear::DatasetKind::kMulran;
  const auto as_mulran = cfear::openBag(bag.string(), options);
  EXPECT_EQ(as_mulran->kind(), cfear::DatasetKind::kMulran);
  const cfear::PolarScan scan = as_mulran->read(0);
  expectReadAsTheFolder(scan, folder->read(0));
  EXPECT_EQ(scan.spin, cfear::SpinDirection::kCounterClockwise);
  EXPECT_EQ(scan.range_resolution_m, cfear::kMulranResolution_m);
}

TEST(BagSensor, EachDatasetsSensorFacts) {
  using cfear::DatasetKind;
  const auto oxford = cfear::sensorScanOptions(DatasetKind::kOxford, cfear::kOxfordBins, 0);
  EXPECT_EQ(oxford.range_resolution_m, cfear::kOxfordResolution_m);
  EXPECT_TRUE(oxford.flag_is_valid);
  // The CIR304-H's resolution changed on 2021-09-21.
  const auto early = cfear::sensorScanOptions(DatasetKind::kBoreas, cfear::kBoreasCir304Bins,
                                              cfear::kBoreasResolutionSwitch_us - 1);
  const auto late = cfear::sensorScanOptions(DatasetKind::kBoreas, cfear::kBoreasCir304Bins,
                                             cfear::kBoreasResolutionSwitch_us);
  EXPECT_EQ(early.range_resolution_m, cfear::kBoreasOldResolution_m);
  EXPECT_EQ(late.range_resolution_m, cfear::kBoreasNewResolution_m);
  EXPECT_FALSE(early.flag_is_valid);
  EXPECT_EQ(
      cfear::sensorScanOptions(DatasetKind::kRadiate, cfear::kRadiateBins, 0).range_resolution_m,
      cfear::kRadiateResolution_m);
  // kAuto leaves the options as given.
  cfear::BagScanOptions given;
  given.range_resolution_m = 0.1;
  EXPECT_EQ(cfear::sensorScanOptions(DatasetKind::kAuto, 100, 0, given).range_resolution_m, 0.1);
}

}  // namespace
