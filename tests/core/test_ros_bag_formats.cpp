// ROS bags written by cfear's writers and read back by openBag, in both formats (ROS 2 .db3
// and ROS 1 .bag): the real Oxford scans come back identical to the folder reader's, field by
// field, with the same ground truth; and every way a bag can be wrong gives one line naming
// the bag (and the topic and message when one message is at fault).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/datasets/bag_writer.h"
#include "cfear/datasets/scan_prefetcher.h"
#include "cfear/error.h"
#include "ros_bag_test_util.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using cfear::test::errorOf;
using cfear::test::isOneLineErrorWith;
using cfear::test::syntheticScan;

class BagFormat : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (ros1() && !cfear::haveRos1Bags()) {
      // What such a build does instead: refuse, saying why, in one line.
      const std::string message = errorOf([&] { cfear::BagWriter writer(path("x")); });
      EXPECT_TRUE(isOneLineErrorWith(
          message, {"this build has no ROS 1 bag support", "librosbag-storage-dev was not found"}));
      GTEST_SKIP() << "this build has no ROS 1 bag support: skipping";
    }
  }
  bool ros1() const { return GetParam() == ".bag"; }
  std::string path(const std::string& stem) const {
    return (dir_.path / stem).string() + GetParam();
  }
  // Image type as this format names it.
  std::string imageType() const { return ros1() ? "sensor_msgs/Image" : "sensor_msgs/msg/Image"; }
  std::string odometryType() const {
    return ros1() ? "nav_msgs/Odometry" : "nav_msgs/msg/Odometry";
  }

  // A bag of `count` synthetic scans 250 ms apart, with ground truth on /gt at mid-sweep.
  std::string smallBag(const std::string& stem, int count = 3) const {
    const std::string p = path(stem);
    cfear::BagWriter bag(p);
    for (int i = 0; i < count; ++i) {
      const auto scan = syntheticScan(1600000000000000 + 250000 * i, 40, 16);
      const auto image = cfear::imageFromPolarScan(scan);
      bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
      cfear::StampedPose pose{scan.timestamp_us, cfear::Se2{2.0 * i, 0, 0.01 * i}.matrix()};
      const auto odometry = cfear::odometryFromPose(pose, "world", "navtech");
      bag.writeOdometry("/gt", odometry.stamp_ns, odometry);
    }
    bag.commit();
    return p;
  }
  std::string openError(const std::string& p, const cfear::BagOptions& options = {}) const {
    return errorOf([&] {
      const auto seq = cfear::openBag(p, options);
      for (std::size_t i = 0; i < seq->size(); ++i) seq->read(i);
    });
  }

  cfear::test::TempFolder dir_{"ros_bag"};
};

TEST_P(BagFormat, OxfordFolderReadsBackIdentical) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const auto folder = cfear::openScanSequence(cfear::test::dataPath("oxford_tiny"));
  const std::string p = path("oxford_tiny");
  if (ros1())
    cfear::writeRos1Bag(p, *folder);
  else
    cfear::writeRos2Bag(p, *folder);
  const auto bag = cfear::openBag(p);
  EXPECT_EQ(bag->kind(), cfear::DatasetKind::kBag);
  ASSERT_EQ(bag->size(), folder->size());
  for (std::size_t i = 0; i < bag->size(); ++i) {
    EXPECT_EQ(bag->entry(i).name, folder->entry(i).name);
    EXPECT_EQ(bag->entry(i).name_stamp_us, folder->entry(i).name_stamp_us);
    cfear::test::expectSameScan(bag->read(i), folder->read(i), "scan " + std::to_string(i));
  }
  ASSERT_TRUE(bag->groundTruth().has_value());
  EXPECT_EQ(bag->groundTruthPath(), p + " topic /gt");
  const auto& gt = *bag->groundTruth();
  const auto& expected = *folder->groundTruth();
  ASSERT_EQ(gt.size(), expected.size());
  for (std::size_t i = 0; i < gt.size(); ++i) {
    EXPECT_EQ(gt[i].timestamp_us, expected[i].timestamp_us);
    // A quaternion of doubles holds the rotation to rounding.
    EXPECT_LT((gt[i].pose - expected[i].pose).cwiseAbs().maxCoeff(), 1e-12) << "pose " << i;
  }
  // openScanSequence takes a bag for a dataset folder, with the default topics.
  const auto detected = cfear::openScanSequence(p);
  EXPECT_EQ(detected->kind(), cfear::DatasetKind::kBag);
  EXPECT_EQ(detected->size(), 11u);
  cfear::BagOptions no_gt;
  no_gt.load_ground_truth = false;
  EXPECT_FALSE(cfear::openBag(p, no_gt)->groundTruth().has_value());
}

// The odometry decodes ahead on several threads (ScanPrefetcher): a bag's reads share one file.
TEST_P(BagFormat, ConcurrentReadsGiveTheSameScans) {
  const auto seq = cfear::openBag(smallBag("threads", 12));
  cfear::ScanPrefetcher prefetcher(*seq, seq->size(), 4);
  for (std::size_t i = 0; i < seq->size(); ++i)
    cfear::test::expectSameScan(prefetcher.next(), seq->read(i), "scan " + std::to_string(i));
}

TEST_P(BagFormat, TruncatedBagsAreRefusedInOneLine) {
  const std::string p = smallBag("whole");
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  for (std::size_t length : {std::size_t{0}, std::size_t{13}, std::size_t{100}, bytes.size() / 3,
                             bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
    const std::string cut = path("cut_" + std::to_string(length));
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
    const std::string message = openError(cut);
    EXPECT_TRUE(isOneLineErrorWith(message, {cut + ": "})) << length << " bytes";
    std::printf("%zu of %zu bytes: %s\n", length, bytes.size(), message.c_str());
  }
  // A damaged file header (SQLite's "SQLite format 3", rosbag's "#ROSBAG V2.0").
  std::string damaged = bytes;
  damaged[3] ^= 0x20;
  const std::string bad = path("damaged");
  std::ofstream(bad, std::ios::binary) << damaged;
  EXPECT_TRUE(isOneLineErrorWith(openError(bad), {bad + ": not a readable ROS"}));
}

TEST_P(BagFormat, MissingTopicListsTheTopicsTheBagHas) {
  const std::string p = smallBag("topics");
  cfear::BagOptions options;
  options.scan_topic = "/radar/polar";
  EXPECT_TRUE(isOneLineErrorWith(
      openError(p, options), {p + ": has no topic /radar/polar (its topics: ",
                              "/Navtech/Polar (" + imageType() + ")", "/gt (" + odometryType()}));
  // No ground-truth topic: no ground truth.
  options.scan_topic = "/Navtech/Polar";
  options.gt_topic = "/ground_truth";
  const auto seq = cfear::openBag(p, options);
  EXPECT_EQ(seq->size(), 3u);
  EXPECT_FALSE(seq->groundTruth().has_value());
}

TEST_P(BagFormat, WrongMessageTypeOnATopic) {
  const std::string p = smallBag("types");
  cfear::BagOptions options;
  options.scan_topic = "/gt";
  EXPECT_TRUE(isOneLineErrorWith(
      openError(p, options), {p + ": topic /gt holds " + odometryType() + ", not " + imageType()}));
  options.scan_topic = "/Navtech/Polar";
  options.gt_topic = "/Navtech/Polar";
  EXPECT_TRUE(isOneLineErrorWith(openError(p, options), {"topic /Navtech/Polar holds " +
                                                         imageType() + ", not " + odometryType()}));
}

TEST_P(BagFormat, WrongEncodingNamesTheMessage) {
  const std::string p = path("encoding");
  {
    cfear::BagWriter bag(p);
    for (int i = 0; i < 3; ++i) {
      auto image = cfear::imageFromPolarScan(syntheticScan(1600000000000000 + 250000 * i, 40, 8));
      if (i == 1) image.encoding = "bgr8";
      bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
    }
    bag.commit();
  }
  EXPECT_TRUE(isOneLineErrorWith(
      openError(p), {p + " (topic /Navtech/Polar, message 1): ", "image encoding is 'bgr8'"}));
}

TEST_P(BagFormat, StampsMustIncrease) {
  const std::string p = path("stamps");
  {
    cfear::BagWriter bag(p);
    const std::int64_t first_us[] = {1600000000000000, 1600000000500000, 1600000000250000};
    for (int i = 0; i < 3; ++i) {
      const auto image = cfear::imageFromPolarScan(syntheticScan(first_us[i], 40, 8));
      bag.writeImage("/Navtech/Polar", 1600000001000000000 + i, image);  // recorded in order
    }
    bag.commit();
  }
  EXPECT_TRUE(isOneLineErrorWith(
      openError(p), {p + " (topic /Navtech/Polar, message 2): header stamp 1600000000250000 us",
                     "not after the previous message's 1600000000500000 us"}));

  const std::string g = path("gt_stamps");
  {
    cfear::BagWriter bag(g);
    const auto image = cfear::imageFromPolarScan(syntheticScan(1600000000000000, 40, 8));
    bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
    for (int i = 0; i < 3; ++i) {
      cfear::StampedPose pose{1600000000000000 + (i == 2 ? 1 : 100000 * i), {}};
      bag.writeOdometry("/gt", 1600000000000000000 + i,
                        cfear::odometryFromPose(pose, "world", "navtech"));
    }
    bag.commit();
  }
  EXPECT_TRUE(isOneLineErrorWith(
      openError(g), {g + " (topic /gt, message 2): header stamp", "not after the previous"}));
}

TEST_P(BagFormat, GroundTruthMustCoverTheScans) {
  const std::string p = path("short_gt");
  {
    cfear::BagWriter bag(p);
    const auto image = cfear::imageFromPolarScan(syntheticScan(1600000000000000, 40, 8));
    bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
    cfear::StampedPose pose{1600000001000000, {}};  // after the only scan
    bag.writeOdometry("/gt", 1600000001000000000, cfear::odometryFromPose(pose, "w", "r"));
    bag.commit();
  }
  EXPECT_TRUE(isOneLineErrorWith(openError(p), {p + " topic /gt: scan 0", "outside"}));
}

TEST_P(BagFormat, EstimateBagHoldsOdometryAndTf) {
  cfear::Trajectory estimate;
  for (int i = 0; i < 5; ++i)
    estimate.push_back({1600000000000000 + 250000 * i, cfear::Se2{1.0 * i, 0, 0}.matrix()});
  const std::string p = path("estimate");
  cfear::writeEstimateBag(p, estimate);
  cfear::BagOptions options;
  options.scan_topic = "/scans";
  EXPECT_TRUE(isOneLineErrorWith(openError(p, options), {"/cfear/odometry (" + odometryType() + ")",
                                                         ros1() ? "/tf (tf2_msgs/TFMessage)"
                                                                : "/tf (tf2_msgs/msg/TFMessage)"}));
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::writeEstimateBag(path("none"), {}); }),
                                 {"no poses"}));
  EXPECT_FALSE(fs::exists(path("none")));
}

TEST_P(BagFormat, UncommittedWriterLeavesNothing) {
  {
    cfear::BagWriter bag(path("abandoned"));
    const auto image = cfear::imageFromPolarScan(syntheticScan(1600000000000000, 40, 8));
    bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
  }
  // A time the format cannot hold is refused at once, and leaves nothing either.
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] {
                                   cfear::BagWriter bag(path("early"));
                                   cfear::OdometryMessage m;
                                   m.stamp_ns = -(std::int64_t{1} << 62);
                                   bag.writeOdometry("/gt", 1, m);
                                 }),
                                 {path("early") + ": "}));
  EXPECT_TRUE(fs::is_empty(dir_.path)) << "left: " << fs::directory_iterator(dir_.path)->path();
}

TEST_P(BagFormat, RosbagInfoReadsOurBag) {
  if (!ros1()) GTEST_SKIP() << "ROS 2 has no reader on Debian 12 to check a .db3 against";
  if (std::system("command -v rosbag > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no rosbag command (Debian's python3-rosbag): skipping the rosbag info check";
  const std::string p = smallBag("info", 4);
  const std::string out = (dir_.path / "info.txt").string();
  const int status = std::system(("rosbag info " + p + " > " + out + " 2>&1").c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("messages:    8"), std::string::npos) << text;
  EXPECT_NE(text.find("sensor_msgs/Image [060021388200f6f0f447d0fcd9c64743]"), std::string::npos)
      << text;
  EXPECT_NE(text.find("nav_msgs/Odometry [cd5e73d190d741a2f92e81eda573aca7]"), std::string::npos)
      << text;
  EXPECT_NE(text.find("/Navtech/Polar   4 msgs"), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(RosBags, BagFormat, ::testing::Values(".db3", ".bag"),
                         [](const auto& info) { return info.param == ".bag" ? "Ros1" : "Ros2"; });

TEST(BagPaths, WhatIsABag) {
  cfear::test::TempFolder dir("bag_paths");
  const std::string db3 = (dir.path / "run_0.db3").string();
  std::ofstream(db3).put('x');
  std::ofstream((dir.path / "metadata.yaml").string()).put('x');
  EXPECT_TRUE(cfear::isBagPath(db3));
  EXPECT_TRUE(cfear::isBagPath(dir.str()));  // a ROS 2 bag folder
  EXPECT_FALSE(cfear::isBagPath((dir.path / "metadata.yaml").string()));
  EXPECT_FALSE(cfear::isBagPath((dir.path / "missing.bag").string()));
  std::ofstream((dir.path / "run_1.db3").string()).put('x');
  EXPECT_FALSE(cfear::isBagPath(dir.str()));  // split bags are not read
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::openBag(dir.str()); }),
                                 {dir.str() + ": folder holds 2 .db3 files"}));
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::openBag(dir.str() + "/nope.bag"); }),
                                 {"nope.bag: no such bag file"}));
  EXPECT_TRUE(isOneLineErrorWith(
      errorOf([&] { cfear::openBag((dir.path / "metadata.yaml").string()); }), {"not a bag"}));
  EXPECT_TRUE(isOneLineErrorWith(errorOf([&] { cfear::BagWriter w(dir.str() + "/x.mcap"); }),
                                 {"x.mcap: not a bag name"}));
}

TEST(BagPaths, Ros2BagFolderReads) {
  cfear::test::TempFolder dir("bag_folder");
  {
    cfear::BagWriter bag((dir.path / "drive_0.db3").string());
    const auto image = cfear::imageFromPolarScan(syntheticScan(1600000000000000, 40, 8));
    bag.writeImage("/Navtech/Polar", image.stamp_ns, image);
    bag.commit();
  }
  const auto seq = cfear::openBag(dir.str());
  EXPECT_EQ(seq->size(), 1u);
  EXPECT_EQ(seq->folder(), dir.str());
  EXPECT_EQ(seq->entry(0).path, (dir.path / "drive_0.db3").string());
  EXPECT_EQ(cfear::detectDatasetKind(dir.str()), cfear::DatasetKind::kBag);
}

}  // namespace
