// Timestamps from hostile files: stamps near the int64 limits, duplicates, non-rigid poses.
// UBSan found signed overflow in the mid-sweep stamp, in the TUM writer and in pairing by
// time; these inputs reproduce each (run them under CFEAR_SANITIZE=1 to see none is left).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/eval/trajectory_pairing.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/polar_scan.h"
#include "cfear/timestamp.h"
#include "png_builder.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using cfear::test::errorOf;

constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();

}  // namespace

TEST(Timestamps, MidSweepStampDoesNotOverflowNearTheLimits) {
  // Halves round up (Oxford's convention), also where first + last overflows int64.
  EXPECT_EQ(cfear::midSweepTimestamp({kInt64Max - 1001, kInt64Max}), kInt64Max - 500);
  EXPECT_EQ(cfear::midSweepTimestamp({kInt64Min, kInt64Max}), 0);
  EXPECT_EQ(cfear::midSweepTimestamp({10, 13}), 12);
  EXPECT_EQ(cfear::midSweepTimestamp({7, 7}), 7);  // not increasing: refused by validation
}

TEST(Timestamps, ScanWithStampsNearTheInt64LimitIsRefused) {
  cfear::test::TempFolder dir("stamps");
  const std::string path = (dir.path / "1547131046353776.png").string();
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.height = 400;
  spec.pixels = cfear::test::navtechPixels(400, cfear::kOxfordBins, kInt64Max - 400 * 625, 625);
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path +
                ": azimuth 0 has timestamp 9223372036854525807 us, outside +-2^53 us (about "
                "285 years around 1970)");
}

TEST(Timestamps, TumWriterHandlesTheMostNegativeStamp) {
  cfear::test::TempFolder dir("tum_min");
  const fs::path path = dir.path / "t.tum";
  cfear::Trajectory t(1);
  t[0].timestamp_us = kInt64Min;
  // The writer writes only what the reader takes back (within +-2^53 us): it refuses the
  // stamp, without the overflow its text once had ...
  EXPECT_EQ(
      errorOf([&] { cfear::writeTrajectory(path.string(), t, cfear::TrajectoryFormat::kTum); }),
      path.string() +
          ": pose 0 has timestamp -9223372036854775808 us, outside what the "
          "format holds: not written");
  EXPECT_FALSE(fs::exists(path));
  // ... and the reader refuses such a stamp written by another program.
  std::ofstream(path) << "-9223372036854.775808 0 0 0 0 0 0 1\n";
  EXPECT_NE(errorOf([&] {
              cfear::readTrajectory(path.string(), cfear::TrajectoryFormat::kTum);
            }).find(path.string() + ":1: timestamp -9223372036854.775808 s is outside"),
            std::string::npos);
}

TEST(Timestamps, PairingFilesWithExtremeStampsIsAnErrorNotAnOverflow) {
  cfear::test::TempFolder dir("pair_extreme");
  const fs::path gt = dir.path / "gt.txt", est = dir.path / "est.txt";
  const std::string pose = " 1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::ofstream(gt) << "0" << pose << "1000" << pose;
  std::ofstream(est) << "0" << pose << "9223372036854775807" << pose;
  EXPECT_EQ(errorOf([&] {
              cfear::readPairedTrajectories({gt.string(), est.string()});
            }),
            est.string() +
                ":2: timestamp '9223372036854775807' is not an integer within [0, 2^53] us "
                "(the Boreas layout has no negative stamps)");
}

TEST(Timestamps, TwoFileNamesForTheSameStampAreRefused) {
  cfear::test::TempFolder dir("dup_names");
  fs::create_directories(dir.path / "radar");
  fs::create_directories(dir.path / "applanix");
  std::ofstream(dir.path / "applanix" / "radar_poses.csv")
      << "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,"
         "angvel_z,angvel_y,angvel_x\n";
  std::ofstream(dir.path / "radar" / "1733239501983835.png") << "x";
  std::ofstream(dir.path / "radar" / "01733239501983835.png") << "x";
  const std::string message = errorOf([&] { cfear::openScanSequence(dir.str()); });
  EXPECT_NE(message.find("names the same timestamp as"), std::string::npos) << message;
  EXPECT_NE(message.find("01733239501983835.png"), std::string::npos) << message;
}

TEST(RigidPoses, AllZeroAndScaledPosesAreRefusedWithFileAndLine) {
  cfear::test::TempFolder dir("rigid");
  const fs::path kitti = dir.path / "k.txt", boreas = dir.path / "b.txt";
  std::ofstream(kitti) << "1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 2 0 0 0 0 2 0\n";
  EXPECT_NE(errorOf([&] {
              cfear::readTrajectory(kitti.string(), cfear::TrajectoryFormat::kKitti);
            }).find(kitti.string() + ":2: the rotation is not orthonormal"),
            std::string::npos);
  std::ofstream(boreas) << "10 1 0 0 0 0 1 0 0 0 0 1 0\n20 0 0 0 0 0 0 0 0 0 0 0 0\n";
  EXPECT_NE(errorOf([&] {
              cfear::readTrajectory(boreas.string(), cfear::TrajectoryFormat::kBoreas);
            }).find(boreas.string() + ":2: the rotation is not orthonormal"),
            std::string::npos);
  // A rotation printed with 3 decimals, as the authors' files are, is still a rotation.
  std::ofstream(kitti) << "0.995 -0.100 0 1.5 0.100 0.995 0 2.5 0 0 1 0\n";
  EXPECT_EQ(cfear::readTrajectory(kitti.string(), cfear::TrajectoryFormat::kKitti).size(), 1u);
}

// Findings of the fuzzers (fuzz/), each the input that found it.
TEST(FuzzFindings, TumStampsReadBackToTheMicrosecond) {
  cfear::test::TempFolder dir("tum_exact");
  const fs::path path = dir.path / "t.tum";
  std::ofstream(path) << "1547131046.3537765 0 0 0 0 0 0 1\n4453963699.149100 0 0 0 0 0 0 1\n";
  const auto t = cfear::readTrajectory(path.string(), cfear::TrajectoryFormat::kTum);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].timestamp_us, 1547131046353777);  // the 7th decimal rounds half up
  EXPECT_EQ(t[1].timestamp_us, 4453963699149100);  // through a double: ...149101
  cfear::writeTrajectory(path.string(), t, cfear::TrajectoryFormat::kTum);
  const auto again = cfear::readTrajectory(path.string(), cfear::TrajectoryFormat::kTum);
  EXPECT_EQ(again[0].timestamp_us, t[0].timestamp_us);
  EXPECT_EQ(again[1].timestamp_us, t[1].timestamp_us);
}

TEST(FuzzFindings, TumTimeBeyondInt64IsRefused) {
  cfear::test::TempFolder dir("tum_huge");
  const fs::path path = dir.path / "t.tum";
  std::ofstream(path) << "1.6e28 0 0 0 0 0 0 1\n";  // once INT64_MIN, then negated by the writer
  EXPECT_EQ(
      errorOf([&] { cfear::readTrajectory(path.string(), cfear::TrajectoryFormat::kTum); }),
      path.string() + ":1: timestamp 1.6e28 s is outside +-2^53 us (about 285 years around 1970)");
}

TEST(FuzzFindings, SubnormalNumbersReadBackAsWritten) {
  cfear::test::TempFolder dir("subnormal");
  const fs::path path = dir.path / "t.tum";
  cfear::Trajectory t(1);
  t[0].timestamp_us = 3000000;
  t[0].pose(0, 3) = 4.9406564584124654e-324;  // the smallest subnormal
  cfear::writeTrajectory(path.string(), t, cfear::TrajectoryFormat::kTum);
  const auto again = cfear::readTrajectory(path.string(), cfear::TrajectoryFormat::kTum);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].pose(0, 3), t[0].pose(0, 3));
}

// Every stage time survives the file (4 decimals), the newer columns included, and a file
// without them (written before they existed) still reads, with those times 0.
TEST(ScanReportCsv, EveryStageTimeRoundTripsAndOldFilesStillRead) {
  cfear::test::TempFolder dir("csv_times");
  const fs::path path = dir.path / "scans.csv";
  cfear::ScanReport r;
  r.timestamp_us = 1547131046480285;
  r.filter_ms = 0.3125;
  r.compensation_ms = 0.0125;
  r.features_ms = 0.25;
  r.registration_ms = 1.375;
  r.keyframe_ms = 0.0625;
  r.process_ms = 2.0625;
  r.decode_ms = 4.5;
  r.reason = cfear::StopReason::kConverged;
  {
    cfear::ScanReportCsvWriter writer(path.string());
    writer.write(r);
    writer.commit();
  }
  const auto back = cfear::readScanReports(path.string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].filter_ms, r.filter_ms);
  EXPECT_EQ(back[0].registration_ms, r.registration_ms);
  EXPECT_EQ(back[0].keyframe_ms, r.keyframe_ms);
  EXPECT_EQ(back[0].process_ms, r.process_ms);
  EXPECT_EQ(back[0].decode_ms, r.decode_ms);
  EXPECT_EQ(back[0].totalMs(), 0.3125 + 0.0125 + 0.25 + 1.375 + 0.0625);

  std::ofstream(path) << "timestamp_us,x_m,y_m,yaw_rad,points,features,filter_ms,compensation_ms,"
                         "features_ms,registration_ms,outer_iterations,inner_iterations,"
                         "correspondences,stop_reason,fallback,keyframe\n"
                         "1547131046480285,0,0,0,4000,300,0.3,0.05,0.29,1.38,3,12,250,"
                         "converged,0,1\n";
  const auto old = cfear::readScanReports(path.string());
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].registration_ms, 1.38);
  EXPECT_EQ(old[0].keyframe_ms, 0.0);
  EXPECT_EQ(old[0].decode_ms, 0.0);
}

TEST(FuzzFindings, ScanReportCountsAboveInt32AreRefused) {
  cfear::test::TempFolder dir("csv_counts");
  const fs::path path = dir.path / "scans.csv";
  std::ofstream(path) << "timestamp_us,x_m,y_m,yaw_rad,points,features,filter_ms,compensation_ms,"
                         "features_ms,registration_ms,outer_iterations,inner_iterations,"
                         "correspondences,stop_reason,fallback,keyframe\n"
                         "1547131046480285,0,0,0,4294967297,300,0.3,0.05,0.29,1.38,3,12,250,"
                         "not run,0,1\n";
  EXPECT_EQ(errorOf([&] { cfear::readScanReports(path.string()); }),
            path.string() +
                ":2: '4294967297' in column points is not a count (a whole number within "
                "0..2^31-1)");  // was read as 1
  // A stage's time of 1e300 ms or a negative one was read, and drawn in the timing figure.
  for (const char* time : {"1e300", "-1e308"}) {
    std::ofstream(path) << "timestamp_us,x_m,y_m,yaw_rad,points,features,filter_ms,compensation_ms,"
                           "features_ms,registration_ms,outer_iterations,inner_iterations,"
                           "correspondences,stop_reason,fallback,keyframe\n"
                           "1547131046480285,0,0,0,4000,300,0.3,0.05,0.29,"
                        << time << ",3,12,250,converged,0,1\n";
    EXPECT_EQ(
        errorOf([&] { cfear::readScanReports(path.string()); }),
        path.string() + ":2: '" + time + "' in column registration_ms is not a time of 0 to 1 day");
  }
}

TEST(FuzzFindings, MulranStampsWhoseDifferenceOverflowsAreRefused) {
  cfear::test::TempFolder dir("mulran_ns");
  const fs::path path = dir.path / "global_pose.csv";
  std::ofstream(path) << "-9000000000000000000,1,0,0,0,0,1,0,0,0,0,1,0\n"
                         "9000000000000000000,1,0,0,1,0,1,0,0,0,0,1,0\n";
  EXPECT_EQ(errorOf([&] { cfear::readMulranGlobalPose(path.string()); }),
            path.string() + ":2: expected t_ns (an integer within +-2^62 ns) and 12 pose values");
}
