// cfear_compare end to end: on the real Oxford scans its CFEAR rows are the very pipeline of
// cfear_odometry (identical trajectories), two runs give identical accuracy figures, the PCL
// rows reach the errors measured against ground truth, the sweep keeps each method's best
// setting, the figure is drawn without a display, and bad input is one error line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "cfear/io/trajectory_io.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;
Result compare(const std::string& args, bool no_display = false) {
  return cfear::test::runTool("cfear_compare", args + " --quiet", no_display);
}

struct CsvRow {
  std::string method, setting;
  double translation = 0, rotation = 0, median_ms = 0;
  int fallbacks = 0, gross_pairs = 0;
};

// results.csv / sweep.csv:
// method,"setting",metric,translation,rotation,median_ms,ratio,fallbacks,gross_pairs,scans,"error"
std::vector<CsvRow> readRows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<CsvRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    CsvRow r;
    const auto q1 = line.find('"'), q2 = line.find('"', q1 + 1);
    r.method = line.substr(0, q1 - 1);
    r.setting = line.substr(q1 + 1, q2 - q1 - 1);
    std::stringstream rest(line.substr(q2 + 2));
    std::string field;
    std::vector<std::string> f;
    while (std::getline(rest, field, ',')) f.push_back(field);
    r.translation = std::stod(f.at(1));
    r.rotation = std::stod(f.at(2));
    r.median_ms = std::stod(f.at(3));
    r.fallbacks = std::stoi(f.at(5));
    r.gross_pairs = std::stoi(f.at(6));
    rows.push_back(r);
  }
  return rows;
}

TEST(CompareTool, RealOxfordScansSamePipelineReproducibleAndMeasured) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("cmp");
  const std::string args = cfear::test::dataPath("oxford_tiny") +
                           " --methods cfear-3-p2d,cfear-ctf-s10,pcl-icp,pcl-ndt --out ";
  const Result first = compare(args + (dir.path / "a").string(), true);
  ASSERT_EQ(first.code, 0) << first.err;
  const Result second = compare(args + (dir.path / "b").string() + " --no-plot");
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(first.out.find("| method | setting | error m/pair |"), std::string::npos) << first.out;
  EXPECT_TRUE(fs::exists(dir.path / "a" / "comparison.md"));
  EXPECT_GT(fs::file_size(dir.path / "a" / "oxford_tiny" / "accuracy_vs_time.png"),
            10000u);  // drawn under Xvfb
  EXPECT_FALSE(fs::exists(dir.path / "b" / "oxford_tiny" / "accuracy_vs_time.png"));

  // Reproducible: the same accuracy figures, to the last digit, in two runs.
  const auto a = readRows(dir.path / "a" / "oxford_tiny" / "results.csv");
  const auto b = readRows(dir.path / "b" / "oxford_tiny" / "results.csv");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  std::map<std::string, CsvRow> by_method;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].method, b[i].method);
    EXPECT_EQ(a[i].setting, b[i].setting);
    EXPECT_EQ(a[i].translation, b[i].translation) << a[i].method;
    EXPECT_EQ(a[i].rotation, b[i].rotation) << a[i].method;
    EXPECT_GT(a[i].median_ms, 0) << a[i].method;
    by_method[a[i].method] = a[i];
  }
  // Against the ground truth: CFEAR within the authors' 0.090 m / 0.107 deg per pair on these
  // scans; PCL's NDT (cell 4 m on filtered points) at 0.069 m and ICP at 0.127 m as measured.
  EXPECT_LT(by_method.at("cfear-3-p2d").translation, 0.090);
  EXPECT_LT(by_method.at("cfear-ctf-s10").translation, 0.084);
  EXPECT_LT(by_method.at("pcl-ndt").translation, 0.1);
  EXPECT_LT(by_method.at("pcl-icp").translation, 0.2);
  EXPECT_GT(by_method.at("pcl-icp").translation, by_method.at("cfear-ctf-s10").translation);

  // The same pipeline as cfear_odometry: its trajectory for the preset is identical.
  const fs::path odo = dir.path / "odo";
  ASSERT_EQ(cfear::test::runTool("cfear_odometry", cfear::test::dataPath("oxford_tiny") +
                                                       " --quiet --preset cfear-ctf-s10 --out " +
                                                       odo.string())
                .code,
            0);
  const auto mine =
      cfear::readTrajectory((dir.path / "a" / "oxford_tiny" / "cfear-ctf-s10_kitti.txt").string(),
                            cfear::TrajectoryFormat::kKitti);
  const auto theirs = cfear::readTrajectory((odo / "trajectory_kitti.txt").string(),
                                            cfear::TrajectoryFormat::kKitti);
  ASSERT_EQ(mine.size(), theirs.size());
  for (std::size_t i = 0; i < mine.size(); ++i)
    EXPECT_TRUE(mine[i].pose.isApprox(theirs[i].pose, 1e-12)) << i;
}

TEST(CompareTool, SweepsOnTheFirstScansAndKeepsTheBestSetting) {
  cfear::test::TempFolder dir("cmpsim");
  const Result r =
      compare("sim:suburban:400 --methods cfear-ctf-s10,pcl-icp --tune-scans 60 --no-plot --out " +
              (dir.path / "res").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path folder = dir.path / "res" / "sim_suburban_400m";
  const auto sweep = readRows(folder / "sweep.csv");
  const auto rows = readRows(folder / "results.csv");
  ASSERT_EQ(sweep.size(), 6u);  // ICP: two inputs x three correspondence distances
  ASSERT_EQ(rows.size(), 2u);
  const CsvRow* best = &sweep[0];
  for (const auto& s : sweep)
    if (s.translation < best->translation) best = &s;
  EXPECT_EQ(rows[1].method, "pcl-icp");
  EXPECT_EQ(rows[1].setting, best->setting);
  EXPECT_NE(r.out.find("KITTI drift"), std::string::npos)
      << r.out;  // 400 m: drift, not pair errors
  EXPECT_NE(r.out.find("Sweep (first 60 scans)"), std::string::npos) << r.out;
  EXPECT_TRUE(std::isfinite(rows[0].translation));
  EXPECT_LT(rows[0].translation, 2.0);  // cfear-ctf-s10 on a simulated drive
}

TEST(CompareTool, BadInputIsOneErrorLine) {
  cfear::test::TempFolder dir("cmpbad");
  const std::string out = " --out " + (dir.path / "res").string();
  const struct {
    std::string args, message;
  } cases[] = {
      {"sim:urban:300 --methods pcl-lidar" + out, "unknown method 'pcl-lidar'"},
      {"sim:urban:-5" + out, "positive number of metres"},
      {"sim:mars" + out, "mars"},
      {(dir.path / "missing").string() + out, "missing"},
      {"sim:urban:300", "--out FOLDER is required"},
      {out, "at least one input"},
      {"sim:urban:300 --tune-scans 1" + out, "--tune-scans"},
      {"sim:urban:300 --frobnicate" + out, "--frobnicate"},
  };
  for (const auto& c : cases) {
    const Result r = compare(c.args);
    EXPECT_EQ(r.code, 1) << c.args;
    EXPECT_NE(r.err.find("cfear_compare: error:"), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "res")) << c.args;  // nothing half-written
  }
}

}  // namespace
