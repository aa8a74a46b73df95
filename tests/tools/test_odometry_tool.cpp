// cfear_odometry end to end: on the real Oxford scans and a simulated drive it writes every
// result file; bad input is one error line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfear/io/scan_report_csv.h"
#include "cfear/io/trajectory_io.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;
Result odometry(const std::string& args) {
  return cfear::test::runTool("cfear_odometry", args + " --quiet");
}

TEST(OdometryTool, RealOxfordScans) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("odo");
  const fs::path out = dir.path / "res";
  const Result r = odometry(cfear::test::dataPath("oxford_tiny") + " --out " + out.string() +
                            " --preset cfear-3-p2d");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| registration |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shorter than 100 m"), std::string::npos)
      << r.out;  // 19 m of ground truth: no drift figure
  const auto kitti = cfear::readTrajectory((out / "trajectory_kitti.txt").string(),
                                           cfear::TrajectoryFormat::kKitti);
  const auto tum =
      cfear::readTrajectory((out / "trajectory.tum").string(), cfear::TrajectoryFormat::kTum);
  const auto boreas =
      cfear::readTrajectory((out / "oxford_tiny.txt").string(), cfear::TrajectoryFormat::kBoreas);
  ASSERT_EQ(kitti.size(), 11u);
  ASSERT_EQ(tum.size(), 11u);
  ASSERT_EQ(boreas.size(), 11u);
  EXPECT_EQ(tum[1].timestamp_us, 1547131046732448);     // mid-sweep stamps
  EXPECT_EQ(boreas[1].timestamp_us, 1547131046606586);  // file stamps
  EXPECT_NEAR(tum[10].pose(0, 3), 19.4, 0.3);           // about the real 19.4 m driven
  std::ifstream csv(out / "scans.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 12);
  std::ifstream config(out / "config.txt");
  std::string text((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("preset = cfear-3-p2d"), std::string::npos);
  EXPECT_NE(text.find("max_keyframes = 4"), std::string::npos);
  // The recorded configuration runs again and gives the same trajectory.
  const fs::path again = dir.path / "again";
  ASSERT_EQ(odometry(cfear::test::dataPath("oxford_tiny") + " --out " + again.string() +
                     " --config " + (out / "config.txt").string() + " --preset cfear-3-p2d")
                .code,
            0);
  std::ifstream a(out / "trajectory_kitti.txt"), b(again / "trajectory_kitti.txt");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>()),
            std::string((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>()));
}

// Decoding ahead on one or two threads hands the odometry the same scans in the same order:
// the trajectories are identical byte for byte.
TEST(OdometryTool, DecodeThreadsDoNotChangeTheTrajectory) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("odo_threads");
  std::string trajectories[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path out = dir.path / ("t" + std::to_string(threads));
    const Result r = odometry(cfear::test::dataPath("oxford_tiny") + " --out " + out.string() +
                              " --decode-threads " + std::to_string(threads));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("11 of 11 scans"), std::string::npos) << r.out;
    for (const char* file : {"trajectory_kitti.txt", "trajectory.tum"}) {
      std::ifstream in(out / file);
      trajectories[threads - 1] +=
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    // Every stage's time is in scans.csv: decoding (a real 1.5 MB PNG takes milliseconds, on
    // a decode thread), the whole call at least the sum of its stages, the keyframe update
    // exactly on the scans that became keyframes.
    const auto reports = cfear::readScanReports((out / "scans.csv").string());
    ASSERT_EQ(reports.size(), 11u);
    for (const auto& s : reports) {
      EXPECT_GT(s.decode_ms, 0.5);
      EXPECT_GE(s.process_ms + 1e-3, s.totalMs());  // each printed to 1e-4 ms
      EXPECT_EQ(s.keyframe_ms > 0, s.keyframe) << s.timestamp_us;
    }
    EXPECT_NE(r.out.find("| decoding (reader threads) |"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("| stage | median ms per scan | p99 ms |"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(trajectories[0].empty());
  EXPECT_EQ(trajectories[0], trajectories[1]);
}

// RADIATE has no ground truth: the run completes, writes the trajectory and says so.
TEST(OdometryTool, RealRadiateScansWithoutGroundTruth) {
  CFEAR_REQUIRE_DATA("radiate_tiny_foggy");
  cfear::test::TempFolder dir("odo_radiate");
  const fs::path out = dir.path / "res";
  const Result r = odometry(cfear::test::dataPath("radiate_tiny_foggy") + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("radiate_tiny_foggy, cfear-ctf-s10, 18 of 18 scans"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("no ground truth"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "drift.txt"));
  EXPECT_FALSE(fs::exists(out / "ground_truth_kitti.txt"));
  const auto tum =
      cfear::readTrajectory((out / "trajectory.tum").string(), cfear::TrajectoryFormat::kTum);
  const auto boreas = cfear::readTrajectory((out / "radiate_tiny_foggy.txt").string(),
                                            cfear::TrajectoryFormat::kBoreas);
  ASSERT_EQ(tum.size(), 18u);
  ASSERT_EQ(boreas.size(), 18u);
  EXPECT_EQ(tum[0].timestamp_us, 1574859771744660 - 124687);  // mid-sweep, frame time = end
  EXPECT_EQ(boreas[0].timestamp_us, 1574859771744660);        // the frame time
  EXPECT_NEAR(tum[17].pose(0, 3), 42.6, 1.0);  // as measured; no ground truth to compare
}

TEST(OdometryTool, SimulatedDriveReportsDrift) {
  cfear::test::TempFolder dir("odosim");
  const Result r = odometry("--simulate urban --length-m 300 --out " + (dir.path / "res").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("drift "), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.path / "res" / "drift.txt"));
}

TEST(OdometryTool, BadInputIsOneErrorLine) {
  cfear::test::TempFolder dir("odobad");
  // A route whose line 51 jumps 5e7 m (the simulator built a world along it to 3 GB).
  const std::string jump = (dir.path / "jump.txt").string();
  {
    std::ofstream route(jump);
    for (int i = 0; i < 60; ++i)
      route << "1 0 0 " << (i == 50 ? 5e7 : 0.5 * i) << " 0 1 0 0 0 0 1 0\n";
  }
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {dir.str() + "/missing", "does not exist"},
           {"--simulate urban --preset cfear-9", "unknown preset 'cfear-9'"},
           {"--simulate urban --set bogus=1", "unknown parameter 'bogus'"},
           {"--simulate urban --set k=zero", "k needs a whole number"},
           {"--simulate urban --decode-threads 0", "--decode-threads must be at least 1"},
           {"--simulate urban --decode-threads two",
            "option '--decode-threads' needs a whole number, got 'two'"},
           {"--simulate moon", "unknown scene 'moon'"},
           {"--simulate urban --config " + dir.str() + "/none.cfg", "none.cfg: cannot open"},
           {"--simulate urban --config " + dir.str(), "cannot read configuration file: a folder"},
           {"--simulate urban --length-m 1e9", "over the simulator's limit of 100000 m"},
           {"--simulate urban --seed -1", "--seed must not be negative"},
           {"--simulate urban --dataset oxford", "--simulate takes none"},
           {"--simulate urban --length-m 20 --trajectory " + jump, "--length-m cannot be given"},
           {dir.str() + " --seed 3", "--seed is for --simulate"},
           {"--simulate urban --set ''", "--set needs a value"},
           {"--simulate urban --config ''", "--config needs a value"},
           {"--simulate urban --trajectory " + jump,
            "jump.txt: the route is 99999978.500000 m long"},
       }) {
    const Result r = odometry(args + " --out " + (dir.path / "o").string());
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.err.rfind("cfear_odometry: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
