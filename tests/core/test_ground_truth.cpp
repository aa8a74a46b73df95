// Ground truth of the three datasets checked against the real files in ../shared/data: the
// evaluation is only as right as these poses, so the facts asserted here were taken from the
// files themselves (row values, counts, path lengths), not from the library's output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "cfear/pose.h"

namespace fs = std::filesystem;

namespace {

const std::string kData = CFEAR_SHARED_DATA_DIR;
const std::string kOxfordFullCsv =
    kData + "/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv";
const std::string kOxfordFullStamps =
    kData + "/oxford_trajectory_gt/2019-01-10-11-46-21_radar.timestamps";
const std::string kTinyCsv = kData + "/oxford_tiny/gt/radar_odometry.csv";
const std::string kTinyStamps = kData + "/oxford_tiny/radar.timestamps";
const std::string kBoreasCsv = kData + "/boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv";

// A user's fresh clone has no ../shared: skip visibly rather than pass silently.
#define REQUIRE_SHARED_DATA()                                               \
  do {                                                                      \
    if (!fs::is_directory(kData))                                           \
      GTEST_SKIP() << "shared data not found at " << kData << ": skipping"; \
  } while (0)

// First column of an Oxford radar.timestamps file ("<us> <valid>").
std::vector<std::int64_t> readStamps(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::int64_t> stamps;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    long long us = 0;
    if (fields >> us) stamps.push_back(us);
  }
  return stamps;
}

Eigen::Matrix4d relative(const cfear::Trajectory& t, std::size_t k) {
  return cfear::rigidInverse(t[k - 1].pose) * t[k].pose;
}

void expectErrorContaining(const std::function<void()>& f,
                           const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const cfear::Error& e) {
    for (const auto& n : needles)
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos)
          << "'" << e.what() << "' lacks '" << n << "'";
  }
}

// A fresh folder per test, removed afterwards.
struct TempFolder {
  fs::path path = fs::path(::testing::TempDir()) /
                  ("cfear_gt_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempFolder() { fs::remove_all(path), fs::create_directories(path); }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

// ---- Oxford ----

TEST(OxfordGroundTruth, FullSequenceChainsToTheKnownPathLength) {
  REQUIRE_SHARED_DATA();
  const auto rows = cfear::readOxfordRadarOdometry(kOxfordFullCsv);
  auto scans = readStamps(kOxfordFullStamps);
  EXPECT_EQ(rows.size(), 8865u);
  ASSERT_EQ(scans.size(), 8867u);
  // The file lists one scan more than the odometry covers: the last scan has no row, and
  // chaining must refuse it rather than invent a pose.
  expectErrorContaining([&] { cfear::chainOxfordRadarOdometry(rows, scans, kOxfordFullCsv); },
                        {kOxfordFullCsv, std::to_string(scans.back())});
  scans.pop_back();
  const auto poses = cfear::chainOxfordRadarOdometry(rows, scans, kOxfordFullCsv);
  ASSERT_EQ(poses.size(), 8866u);
  EXPECT_EQ(poses[0].pose, Eigen::Matrix4d::Identity());
  for (std::size_t i = 1; i < poses.size(); ++i)
    ASSERT_GT(poses[i].timestamp_us, poses[i - 1].timestamp_us) << "pose " << i;
  EXPECT_NEAR(cfear::pathLength_m(poses), 9024.6, 0.5);
}

TEST(OxfordGroundTruth, TinySequenceMatchesTheCsvRows) {
  REQUIRE_SHARED_DATA();
  const auto rows = cfear::readOxfordRadarOdometry(kTinyCsv);
  const auto scans = readStamps(kTinyStamps);
  ASSERT_EQ(scans.size(), 11u);
  const auto poses = cfear::chainOxfordRadarOdometry(rows, scans, kTinyCsv);
  ASSERT_EQ(poses.size(), 11u);
  EXPECT_EQ(poses[0].pose, Eigen::Matrix4d::Identity());
  // Row "1547131046732448,1547131046480034,2.402550,-0.022744,...,-0.011546,
  // 1547131046606586,1547131046353776" of the csv.
  ASSERT_EQ(scans[1], 1547131046606586);
  const auto first = cfear::Se2::fromMatrix(relative(poses, 1));
  EXPECT_NEAR(first.x_m, 2.402550, 1e-9);
  EXPECT_NEAR(first.y_m, -0.022744, 1e-9);
  EXPECT_NEAR(first.yaw_rad, -0.011546, 1e-9);
  // Pose stamps are mid-sweep (the rows' source/destination stamps), not the file names.
  EXPECT_EQ(poses[0].timestamp_us, 1547131046480034);
  EXPECT_EQ(poses[1].timestamp_us, 1547131046732448);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const cfear::OxfordOdometryRow& r) {
      return r.source_radar_timestamp_us == scans[i];
    });
    ASSERT_NE(row, rows.end());
    EXPECT_EQ(poses[i].timestamp_us, row->source_timestamp_us) << "pose " << i;
    // Each step is exactly its row's motion (roll, pitch are 0 here) ...
    const auto step = cfear::Se2::fromMatrix(relative(poses, i));
    EXPECT_NEAR(step.x_m, row->x, 1e-9) << "step " << i;
    EXPECT_NEAR(step.y_m, row->y, 1e-9) << "step " << i;
    EXPECT_NEAR(step.yaw_rad, row->yaw, 1e-9) << "step " << i;
    // ... and x is forward: the car brakes from 2.40 to 1.58 m per scan (csv x column),
    // always along +x with little sideways motion.
    EXPECT_GT(step.x_m, 1.5) << "step " << i;
    EXPECT_LT(std::abs(step.y_m), 0.05) << "step " << i;
  }
}

TEST(OxfordGroundTruth, MissingRowThrowsNamingBothScans) {
  REQUIRE_SHARED_DATA();
  auto rows = cfear::readOxfordRadarOdometry(kTinyCsv);
  const auto scans = readStamps(kTinyStamps);
  ASSERT_EQ(scans.size(), 11u);
  const auto n = rows.size();
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [&](const cfear::OxfordOdometryRow& r) {
                              return r.source_radar_timestamp_us == scans[5];
                            }),
             rows.end());
  ASSERT_EQ(rows.size(), n - 1);
  expectErrorContaining([&] { cfear::chainOxfordRadarOdometry(rows, scans, kTinyCsv); },
                        {kTinyCsv, std::to_string(scans[4]), std::to_string(scans[5])});
}

// ---- Boreas ----

namespace {
// vel_east, vel_north (columns 5 and 6) per row, parsed independently of the library.
std::vector<double> boreasHorizontalSpeeds(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> speeds;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    speeds.push_back(std::hypot(v.at(4), v.at(5)));
  }
  return speeds;
}
}  // namespace

TEST(BoreasGroundTruth, PlanarTrajectoryOfTheRealSequence) {
  REQUIRE_SHARED_DATA();
  const auto rows = cfear::readBoreasRadarPoses(kBoreasCsv);
  ASSERT_EQ(rows.size(), 4134u);
  const auto speeds = boreasHorizontalSpeeds(kBoreasCsv);
  ASSERT_EQ(speeds.size(), rows.size());
  std::vector<std::int64_t> stamps;
  for (const auto& r : rows) stamps.push_back(r.gps_time_us);
  const auto poses = cfear::boreasPlanarTrajectory(rows, stamps, kBoreasCsv);
  ASSERT_EQ(poses.size(), rows.size());
  EXPECT_TRUE(poses[0].pose.isApprox(Eigen::Matrix4d::Identity(), 1e-9)) << poses[0].pose;
  int moving = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Matrix4d& T = poses[k].pose;
    EXPECT_EQ(poses[k].timestamp_us, rows[k].gps_time_us);
    // Se2: z = 0 and a rotation about z only.
    ASSERT_EQ(Eigen::RowVector4d(T.row(2)), Eigen::RowVector4d(0, 0, 1, 0)) << k;
    ASSERT_TRUE(T(0, 2) == 0.0 && T(1, 2) == 0.0) << k;
    if (k == 0) continue;
    const Eigen::Matrix4d rel = relative(poses, k);
    const double dt = (poses[k].timestamp_us - poses[k - 1].timestamp_us) * 1e-6;
    const double step_m = Eigen::Vector3d(rel.topRightCorner<3, 1>()).norm();
    EXPECT_LT(step_m / dt, 30.0) << "frame " << k;
    // Radar x is forward: a moving vehicle never steps backwards along it.
    if (speeds[k] > 2.0) {
      ++moving;
      EXPECT_GE(rel(0, 3), -0.05) << "frame " << k << " speed " << speeds[k];
    }
  }
  EXPECT_GT(moving, 1000) << "the sequence is a drive, most frames move";
  // The planar path must match the horizontal path in easting/northing (pitch/roll and
  // altitude changes account for well under 1%).
  double enu_length = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    enu_length +=
        std::hypot(rows[k].easting - rows[k - 1].easting, rows[k].northing - rows[k - 1].northing);
  EXPECT_GT(enu_length, 100.0);
  EXPECT_NEAR(cfear::pathLength_m(poses), enu_length, 0.01 * enu_length);
}

// pyboreas' convention, written out as pyboreas writes it (utils.py): C_enu_sensor =
// roll(r) @ pitch(p) @ yaw(y) with its passive elementary rotations.
static Eigen::Matrix3d pyboreasRotation(double y, double p, double r) {
  Eigen::Matrix3d roll, pitch, yaw;
  roll << 1, 0, 0, 0, std::cos(r), std::sin(r), 0, -std::sin(r), std::cos(r);
  pitch << std::cos(p), 0, -std::sin(p), 0, 1, 0, std::sin(p), 0, std::cos(p);
  yaw << std::cos(y), std::sin(y), 0, -std::sin(y), std::cos(y), 0, 0, 0, 1;
  return roll * pitch * yaw;
}

// Known headings on an upright radar (roll = pitch = 0): pyboreas' rotation is then Rz(-h),
// so the radar's yaw in ENU is -heading and the relative planar poses are
// yaw_k = -(h_k - h_0), t_k = Rz(h_0) (e_k - e_0, n_k - n_0). With roll and pitch the
// rotation must equal pyboreas' product too.
TEST(BoreasGroundTruth, KnownHeadingsFollowPyboreasConvention) {
  std::vector<cfear::BoreasPoseRow> rows;
  const double headings[] = {0.5, 0.6, 0.9, -2.0};
  for (int k = 0; k < 4; ++k) {
    cfear::BoreasPoseRow r;
    r.gps_time_us = 1000000 * (k + 1);
    r.easting = 620000 + 3.0 * k;
    r.northing = 4840000 - 1.5 * k * k;
    r.altitude = 150;
    r.heading = headings[k];
    rows.push_back(r);
  }
  std::vector<std::int64_t> stamps;
  for (const auto& r : rows) stamps.push_back(r.gps_time_us);
  const auto poses = cfear::boreasPlanarTrajectory(rows, stamps, "known.csv");
  ASSERT_EQ(poses.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const cfear::Se2 p = cfear::Se2::fromMatrix(poses[k].pose);
    const double de = rows[k].easting - rows[0].easting, dn = rows[k].northing - rows[0].northing;
    const double h0 = headings[0];
    EXPECT_NEAR(p.x_m, std::cos(h0) * de - std::sin(h0) * dn, 1e-9) << k;
    EXPECT_NEAR(p.y_m, std::sin(h0) * de + std::cos(h0) * dn, 1e-9) << k;
    EXPECT_NEAR(std::remainder(p.yaw_rad + (headings[k] - h0), cfear::kTwoPi), 0.0, 1e-12) << k;
  }
  cfear::BoreasPoseRow tilted = rows[2];
  tilted.roll = 3.1;  // the real radar hangs upside down
  tilted.pitch = 0.04;
  const Eigen::Matrix4d T = cfear::boreasEnuPose(tilted);
  const Eigen::Matrix3d expected = pyboreasRotation(0.9, 0.04, 3.1);
  const Eigen::Matrix3d got = T.topLeftCorner<3, 3>();
  EXPECT_TRUE(got.isApprox(expected, 1e-14)) << got;
  EXPECT_EQ(T(0, 3), tilted.easting);
  EXPECT_EQ(T(2, 3), tilted.altitude);
}

TEST(BoreasGroundTruth, StampWithoutRowThrows) {
  REQUIRE_SHARED_DATA();
  const auto rows = cfear::readBoreasRadarPoses(kBoreasCsv);
  ASSERT_GT(rows.size(), 10u);
  for (std::int64_t bad :
       {rows[5].gps_time_us + 1, rows.front().gps_time_us - 1, rows.back().gps_time_us + 1}) {
    const std::vector<std::int64_t> stamps = {rows[0].gps_time_us, bad};
    expectErrorContaining([&] { cfear::boreasPlanarTrajectory(rows, stamps, kBoreasCsv); },
                          {kBoreasCsv, std::to_string(bad)});
  }
}

TEST(BoreasGroundTruth, BackwardsGpsTimeNamesFileAndLine) {
  TempFolder tmp;
  const std::string header =
      "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,angvel_z,"
      "angvel_y,angvel_x\n";
  const auto row = [](long long t) {
    return std::to_string(t) + ",623422.85,4848820.47,153.97,0,0,0,3.126,0.0318,0.2567,0,0,0\n";
  };
  const std::string good = (tmp.path / "good.csv").string();
  std::ofstream(good) << header << row(1630597331060160) << row(1630597331310779);
  EXPECT_EQ(cfear::readBoreasRadarPoses(good).size(), 2u);
  for (long long third : {1630597331200000LL, 1630597331310779LL}) {  // backwards, repeated
    const std::string path = (tmp.path / "bad.csv").string();
    std::ofstream(path) << header << row(1630597331060160) << row(1630597331310779) << row(third);
    expectErrorContaining([&] { cfear::readBoreasRadarPoses(path); }, {path + ":4:"});
  }
}

// ---- MulRan (no real global_pose.csv is available: a synthetic drive on a circle) ----

namespace {
constexpr double kRadius = 20.0, kStepRad = 0.2;
constexpr std::int64_t kT0 = 1564718976000000000, kDtNs = 100000000;  // 10 Hz INS
constexpr int kRows = 40;                                             // 8 rad: crosses +-pi
// Vehicle heading theta at (R sin theta, R (1 - cos theta)): starts at the origin facing +x.
cfear::Se2 circle(double theta) {
  return {kRadius * std::sin(theta), kRadius * (1 - std::cos(theta)), theta};
}

std::string writeCircle(const fs::path& folder) {
  const std::string path = (folder / "global_pose.csv").string();
  std::ofstream out(path);
  for (int k = 0; k < kRows; ++k) {
    const auto p = circle(k * kStepRad);
    const Eigen::Matrix4d T = cfear::Se2{p.x_m, p.y_m, p.yaw_rad}.matrix();
    out << kT0 + k * kDtNs;
    char buf[32];
    for (int i = 0; i < 12; ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", T(i / 4, i % 4));
      out << ',' << buf;
    }
    out << '\n';
  }
  return path;
}

double angleDiff(double a, double b) { return std::remainder(a - b, cfear::kTwoPi); }
}  // namespace

TEST(MulranGroundTruth, InterpolatesLinearlyBetweenRows) {
  TempFolder tmp;
  const auto path = writeCircle(tmp.path);
  const auto rows = cfear::readMulranGlobalPose(path);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kRows));
  // First scan exactly at row 0 (identity), so relative poses equal the circle's poses.
  std::vector<std::int64_t> times = {kT0};
  std::vector<std::pair<int, double>> where = {{0, 0.0}};  // (row, fraction to the next row)
  for (int k : {0, 3, 15, 16, 31, kRows - 2})
    for (double s : {0.5, 0.25}) {
      times.push_back(kT0 + k * kDtNs + static_cast<std::int64_t>(s * kDtNs));
      where.push_back({k, s});
    }
  times.push_back(kT0 + (kRows - 1) * kDtNs);  // exactly on the last row is inside the span
  where.push_back({kRows - 1, 0.0});
  const auto poses = cfear::mulranPlanarTrajectory(rows, times, path);
  ASSERT_EQ(poses.size(), times.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto [k, s] = where[i];
    const auto a = circle(k * kStepRad), b = circle((k + 1) * kStepRad);
    const auto got = cfear::Se2::fromMatrix(poses[i].pose);
    EXPECT_EQ(poses[i].timestamp_us, times[i] / 1000);
    // Linear in x, y (a chord, not the arc) and in yaw, also across the +-pi wrap (k = 15, 16).
    EXPECT_NEAR(got.x_m, a.x_m + s * (b.x_m - a.x_m), 1e-9) << "row " << k << " s " << s;
    EXPECT_NEAR(got.y_m, a.y_m + s * (b.y_m - a.y_m), 1e-9) << "row " << k << " s " << s;
    EXPECT_NEAR(angleDiff(got.yaw_rad, (k + s) * kStepRad), 0.0, 1e-9) << "row " << k << " s " << s;
  }
}

TEST(MulranGroundTruth, PosesAreRelativeToTheFirstScan) {
  TempFolder tmp;
  const auto path = writeCircle(tmp.path);
  const auto rows = cfear::readMulranGlobalPose(path);
  // Start at row 10: that scan becomes identity and row 20 is the circle's motion in its frame.
  const auto poses =
      cfear::mulranPlanarTrajectory(rows, {kT0 + 10 * kDtNs, kT0 + 20 * kDtNs}, path);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_TRUE(poses[0].pose.isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  const auto a = circle(10 * kStepRad), b = circle(20 * kStepRad);
  const Eigen::Matrix4d expected =
      cfear::rigidInverse(cfear::Se2{a.x_m, a.y_m, a.yaw_rad}.matrix()) *
      cfear::Se2{b.x_m, b.y_m, b.yaw_rad}.matrix();
  EXPECT_TRUE(poses[1].pose.isApprox(expected, 1e-9)) << poses[1].pose << "\n" << expected;
}

TEST(MulranGroundTruth, TimeOutsideTheSpanThrows) {
  TempFolder tmp;
  const auto path = writeCircle(tmp.path);
  const auto rows = cfear::readMulranGlobalPose(path);
  for (std::int64_t t : {kT0 - 1, kT0 + (kRows - 1) * kDtNs + 1})
    expectErrorContaining(
        [&] {
          cfear::mulranPlanarTrajectory(rows, {kT0, t}, path);
        },
        {path, std::to_string(t)});
}
