// The conversions between cfear's types and the ROS messages of a radar bag: a scan image in
// the Oxford and the plain layout (and which one "auto" takes), the refusals of a malformed
// image, and poses as Odometry with the ground truth interpolated at the scans' times.
#include <gtest/gtest.h>

#include <cmath>

#include "cfear/angles.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/ros_messages.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "ros_bag_test_util.h"
#include "test_data.h"

namespace {

using cfear::test::errorOf;
using cfear::test::isOneLineErrorWith;
using cfear::test::syntheticScan;

TEST(RosImage, OxfordLayoutRoundTripsEveryField) {
  const cfear::PolarScan scan = syntheticScan(1547131046353776);
  const cfear::ImageMessage image = cfear::imageFromPolarScan(scan);
  EXPECT_EQ(image.encoding, "mono8");
  EXPECT_EQ(image.height, 400u);
  EXPECT_EQ(image.width, 64u + 11u);
  EXPECT_EQ(image.step, image.width);
  EXPECT_EQ(image.frame_id, "navtech");
  // Stamped as Oxford names a scan: the first azimuth's time.
  EXPECT_EQ(image.stamp_ns, 1547131046353776LL * 1000);
  for (auto layout : {cfear::ImageLayout::kAuto, cfear::ImageLayout::kOxford}) {
    cfear::BagScanOptions options;
    options.layout = layout;
    cfear::test::expectSameScan(cfear::polarScanFromImage(image, options, "here"), scan,
                                "layout " + std::to_string(static_cast<int>(layout)));
  }
}

TEST(RosImage, RealOxfordScanRoundTrips) {
  CFEAR_REQUIRE_DATA("oxford_tiny/radar/1547131046353776.png");
  const auto scan =
      cfear::decodeOxfordScan(cfear::test::dataPath("oxford_tiny/radar/1547131046353776.png"));
  cfear::test::expectSameScan(
      cfear::polarScanFromImage(cfear::imageFromPolarScan(scan), {}, "here"), scan, "real");
}

TEST(RosImage, StepPaddingIsSkipped) {
  const cfear::PolarScan scan = syntheticScan(1000000, 40, 16);
  cfear::ImageMessage image = cfear::imageFromPolarScan(scan);
  cfear::ImageMessage padded = image;
  padded.step = image.width + 5;
  padded.data.assign(static_cast<std::size_t>(padded.step) * padded.height, 0xee);
  for (std::uint32_t r = 0; r < image.height; ++r)
    std::copy_n(image.data.data() + r * image.step, image.width,
                padded.data.data() + r * padded.step);
  cfear::test::expectSameScan(cfear::polarScanFromImage(padded, {}, "here"), scan, "padded");
}

TEST(RosImage, PlainLayoutSpreadsAzimuthsAndTimesOverOneSweep) {
  cfear::ImageMessage image;
  image.stamp_ns = 1600000000123456789;
  image.height = 400;
  image.width = 100;
  image.step = 100;
  image.encoding = "8UC1";
  image.data.assign(400 * 100, 0);  // zero metadata columns cannot be a sweep: auto -> plain
  for (std::size_t i = 0; i < image.data.size(); ++i) image.data[i] = i % 251;
  for (std::size_t r = 0; r < 400; ++r) std::fill_n(image.data.begin() + r * 100, 11, 0);
  for (auto layout : {cfear::ImageLayout::kAuto, cfear::ImageLayout::kPlain}) {
    cfear::BagScanOptions options;
    options.layout = layout;
    const cfear::PolarScan scan = cfear::polarScanFromImage(image, options, "here");
    EXPECT_EQ(scan.num_azimuths, 400);
    EXPECT_EQ(scan.num_bins, 100);  // every column is a range bin
    EXPECT_EQ(scan.row(3)[20], image.data[3 * 100 + 20]);
    EXPECT_DOUBLE_EQ(scan.azimuth_rad[100], cfear::kPi / 2);
    EXPECT_EQ(scan.timestamp_us, 1600000000123456);  // the header stamp is mid-sweep
    EXPECT_EQ(scan.name, "1600000000123456");
    EXPECT_NEAR(scan.sweepDuration_s(), 0.25, 1e-5);  // 4 Hz by default
    EXPECT_EQ(scan.azimuth_time_us[1] - scan.azimuth_time_us[0], 625);
    EXPECT_EQ(scan.range_resolution_m, 0.0438);
  }
  cfear::BagScanOptions slow;
  slow.rotation_hz = 2.0;
  EXPECT_NEAR(cfear::polarScanFromImage(image, slow, "here").sweepDuration_s(), 0.5, 1e-5);
  // Forced Oxford: the zero metadata are refused, naming the image.
  cfear::BagScanOptions oxford;
  oxford.layout = cfear::ImageLayout::kOxford;
  EXPECT_TRUE(isOneLineErrorWith(
      errorOf([&] { cfear::polarScanFromImage(image, oxford, "bag (topic /x, message 2)"); }),
      {"bag (topic /x, message 2): ", "azimuth"}));
}

TEST(RosImage, OptionsSetTheSensorFacts) {
  cfear::BagScanOptions options;
  options.range_resolution_m = 0.04381;
  options.range_offset_m = -0.31;
  options.spin = cfear::SpinDirection::kCounterClockwise;
  options.sensor = "CIR304-H";
  options.flag_is_valid = false;
  const auto scan =
      cfear::polarScanFromImage(cfear::imageFromPolarScan(syntheticScan(5000000)), options, "here");
  EXPECT_EQ(scan.range_resolution_m, 0.04381);
  EXPECT_EQ(scan.range_offset_m, -0.31);
  EXPECT_EQ(scan.spin, cfear::SpinDirection::kCounterClockwise);
  EXPECT_EQ(scan.sensor, "CIR304-H");
  EXPECT_EQ(scan.valid, std::vector<std::uint8_t>(400, 1));
}

TEST(RosImage, MalformedImagesAreOneLineErrorsNamingWhere) {
  const cfear::ImageMessage good = cfear::imageFromPolarScan(syntheticScan(5000000, 40, 8));
  const std::string where = "b.db3 (topic /Navtech/Polar, message 7)";
  const auto refused = [&](const std::function<void(cfear::ImageMessage&)>& spoil,
                           std::initializer_list<std::string> parts) {
    cfear::ImageMessage image = good;
    spoil(image);
    const std::string message = errorOf([&] { cfear::polarScanFromImage(image, {}, where); });
    EXPECT_TRUE(isOneLineErrorWith(message, parts));
    EXPECT_EQ(message.rfind(where + ": ", 0), 0u) << message;
  };
  refused([](auto& m) { m.encoding = "rgb8"; }, {"encoding is 'rgb8'", "mono8"});
  refused([](auto& m) { m.encoding = "mono16"; }, {"'mono16'"});
  refused([](auto& m) { m.step = m.width - 1; }, {"step 18 is less than its width 19"});
  refused([](auto& m) { m.data.pop_back(); }, {"759 bytes; step x height is 760"});
  refused([](auto& m) { m.data.push_back(0); }, {"761 bytes"});
  refused([](auto& m) { m.height = 0, m.data.clear(); }, {"empty (0 x 19)"});
  refused([](auto& m) { m.width = 0, m.step = 0, m.data.clear(); }, {"empty"});
  refused([](auto& m) { m.width = m.step = 70000, m.data.assign(70000ull * m.height, 0); },
          {"larger than a radar scan"});
  cfear::BagScanOptions fast;
  fast.rotation_hz = 0;
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::polarScanFromImage(good, fast, where); }),
                                 {where, "rotation rate"}));
  cfear::BagScanOptions bad_resolution;
  bad_resolution.range_resolution_m = 0;
  EXPECT_TRUE(
      isOneLineErrorWith(errorOf([&] { cfear::polarScanFromImage(good, bad_resolution, where); }),
                         {where, "resolution"}));
}

TEST(RosOdometry, PoseRoundTripsThroughTheQuaternion) {
  cfear::StampedPose pose;
  pose.timestamp_us = 1547131046480034;
  pose.pose = cfear::poseFromXyzRpy(12.5, -3.25, 0.5, 0.02, -0.01, 2.9);
  const cfear::OdometryMessage m = cfear::odometryFromPose(pose, "world", "navtech");
  EXPECT_EQ(m.stamp_ns, 1547131046480034000);
  EXPECT_EQ(m.frame_id, "world");
  EXPECT_EQ(m.child_frame_id, "navtech");
  EXPECT_EQ(m.position[0], 12.5);
  EXPECT_NEAR(std::hypot(std::hypot(m.orientation[0], m.orientation[1]),
                         std::hypot(m.orientation[2], m.orientation[3])),
              1.0, 1e-15);
  EXPECT_TRUE(cfear::poseFromOdometry(m, "here").isApprox(pose.pose, 1e-14));

  cfear::OdometryMessage bad = m;
  bad.orientation[0] = bad.orientation[1] = bad.orientation[2] = bad.orientation[3] = 0;
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::poseFromOdometry(bad, "gt 3"); }),
                                 {"gt 3: ", "not a rotation"}));
  bad = m;
  bad.position[1] = NAN;
  EXPECT_TRUE(
      isOneLineErrorWith(errorOf([&] { cfear::poseFromOdometry(bad, "gt 3"); }), {"not finite"}));
}

TEST(RosOdometry, GroundTruthIsInterpolatedAtTheScansAndRelativeToTheFirst) {
  std::vector<cfear::OdometryMessage> gt;
  for (int k = 0; k < 4; ++k) {
    cfear::StampedPose p;
    p.timestamp_us = 1000000 + 100000 * k;  // 10 Hz
    p.pose = cfear::Se2{100.0 + 2.0 * k, 50.0, 0.1 * k}.matrix();
    gt.push_back(cfear::odometryFromPose(p, "world", "navtech"));
  }
  // A scan exactly on a message, one between two, one on the last.
  const auto trajectory = cfear::groundTruthAtScans(gt, {1100000, 1150000, 1300000}, "gt");
  ASSERT_EQ(trajectory.size(), 3u);
  EXPECT_EQ(trajectory[1].timestamp_us, 1150000);
  EXPECT_TRUE(trajectory[0].pose.isApprox(Eigen::Matrix4d::Identity(), 1e-15));
  const auto at = [](double x, double yaw) { return cfear::Se2{x, 50.0, yaw}.matrix(); };
  const Eigen::Matrix4d first_inv = cfear::rigidInverse(at(102, 0.1));
  EXPECT_TRUE(trajectory[1].pose.isApprox(first_inv * at(103, 0.15), 1e-12));
  EXPECT_TRUE(trajectory[2].pose.isApprox(first_inv * at(106, 0.3), 1e-12));

  EXPECT_TRUE(
      isOneLineErrorWith(errorOf([&] {
                           cfear::groundTruthAtScans(gt, {1100000, 1300001}, "b.bag topic /gt");
                         }),
                         {"b.bag topic /gt: ", "scan 1 at 1300001 us", "[1000000, 1300000]"}));
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::groundTruthAtScans(gt, {999999}, "gt"); }),
                                 {"outside"}));
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::groundTruthAtScans({}, {1}, "gt"); }),
                                 {"no ground-truth messages"}));
}

}  // namespace
