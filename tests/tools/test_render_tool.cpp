// Offscreen rendering with no display at all: cfear_render (and cfear_odometry --render)
// start their own Xvfb, never crash, and the images show what they should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "test_data.h"

namespace fs = std::filesystem;

namespace {

// No DISPLAY: the tools must provide their own X server.
int run(const std::string& tool, const std::string& args, std::string* err = nullptr) {
  const auto r = cfear::test::runTool(tool, args, /*no_display=*/true);
  if (err) *err = r.err;
  return r.code;
}

std::size_t pixelsNear(const cv::Mat& bgr, int r, int g, int b, int tolerance) {
  std::size_t n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      n += std::abs(p[2] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
           std::abs(p[0] - b) <= tolerance;
    }
  return n;
}

TEST(RenderTool, FiguresWithoutADisplay) {
  cfear::test::TempFolder dir("render");
  const fs::path res = dir.path / "res";
  ASSERT_EQ(run("cfear_odometry", "--simulate urban --length-m 300 --quiet --out " + res.string()),
            0);
  std::string err;
  ASSERT_EQ(run("cfear_render", res.string(), &err), 0) << err;
  const std::pair<const char*, cv::Size> expected[] = {{"trajectory.png", {1000, 1000}},
                                                       {"drift.png", {1000, 600}},
                                                       {"timing.png", {1200, 600}},
                                                       {"keyframe_map.png", {1000, 1000}}};
  for (const auto& [name, size] : expected) {
    const cv::Mat image = cv::imread((res / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_EQ(image.size(), size) << name;
    cv::Scalar mean, stddev;
    cv::meanStdDev(image, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << name << " is blank";
  }
  // Both lines are drawn: the estimate (31, 100, 200) and the ground truth (228, 26, 28).
  const cv::Mat trajectory = cv::imread((res / "trajectory.png").string(), cv::IMREAD_COLOR);
  EXPECT_GT(pixelsNear(trajectory, 228, 26, 28, 40), 300u);
  EXPECT_GT(pixelsNear(trajectory, 31, 100, 200, 40), 300u);
  // A perfect estimate must not hide the ground truth: with the estimate replaced by the
  // ground truth itself, the ground truth's band still shows on both sides of the line.
  fs::copy_file(res / "ground_truth_kitti.txt", res / "trajectory_kitti.txt",
                fs::copy_options::overwrite_existing);
  const fs::path perfect = dir.path / "perfect";
  ASSERT_EQ(run("cfear_render", res.string() + " --out " + perfect.string(), &err), 0) << err;
  const cv::Mat same = cv::imread((perfect / "trajectory.png").string(), cv::IMREAD_COLOR);
  EXPECT_GT(pixelsNear(same, 228, 26, 28, 40), 300u);
  EXPECT_GT(pixelsNear(same, 31, 100, 200, 40), 300u);
}

TEST(RenderTool, ScanImageAndBadInput) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("renderscan");
  const fs::path res = dir.path / "res";
  ASSERT_EQ(run("cfear_odometry",
                cfear::test::dataPath("oxford_tiny") + " --quiet --out " + res.string()),
            0);
  std::string err;
  ASSERT_EQ(
      run("cfear_render",
          res.string() + " --scan " + cfear::test::dataPath("oxford_tiny") + " --index 3", &err),
      0)
      << err;
  const cv::Mat scan = cv::imread((res / "scan_1547131047108396.jpg").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(scan.empty());
  // A JPEG: single red pixels blur, so count clearly reddish and greenish ones.
  std::size_t red = 0, green = 0;
  for (int y = 0; y < scan.rows; ++y)
    for (int x = 0; x < scan.cols; ++x) {
      const cv::Vec3b p = scan.at<cv::Vec3b>(y, x);
      red += p[2] > 140 && p[2] > p[1] + 60 && p[2] > p[0] + 60;    // k-strongest points
      green += p[1] > 140 && p[1] > p[2] + 60 && p[1] > p[0] + 60;  // surface points and normals
    }
  EXPECT_GT(red, 200u);
  EXPECT_GT(green, 100u);
  EXPECT_NE(run("cfear_render", (dir.path / "nothing").string(), &err), 0);
  EXPECT_EQ(err.rfind("cfear_render: error: ", 0), 0u) << err;
  EXPECT_NE(err.find("not found (is this a cfear_odometry results folder?)"), std::string::npos)
      << err;
  EXPECT_NE(
      run("cfear_render",
          res.string() + " --scan " + cfear::test::dataPath("oxford_tiny") + " --index 99", &err),
      0);
  EXPECT_NE(err.find("--index 99 is outside 0..10"), std::string::npos) << err;
  EXPECT_NE(run("cfear_render", res.string() + " --index 3", &err), 0);  // was ignored
  EXPECT_NE(err.find("give --scan too"), std::string::npos) << err;
}

// Trajectories the plots cannot place: empty, NaN, or at 1e300 m (VTK's tick placement hung
// there for over 120 s) are one error line; one pose is a figure without VTK warnings.
TEST(RenderTool, TrajectoriesItCannotDrawAreOneErrorLineAndOnePoseDrawsQuietly) {
  cfear::test::TempFolder dir("renderbad");
  const auto folderWith = [&](const std::string& name, const std::string& rows) {
    const fs::path res = dir.path / name;
    fs::create_directories(res);
    std::ofstream(res / "trajectory_kitti.txt") << rows;
    return res.string();
  };
  const std::string identity = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::string err;
  for (const auto& [name, rows, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"empty", "", "holds no pose"},
           {"far", identity + "1 0 0 1e300 0 1 0 0 0 0 1 0\n",
            "trajectory_kitti.txt:2: the pose lies over 1e8 m"},
           {"zeros", "0 0 0 0 0 0 0 0 0 0 0 0\n", "not orthonormal"},
       }) {
    EXPECT_NE(run("cfear_render", folderWith(name, rows), &err), 0) << name;
    EXPECT_EQ(err.rfind("cfear_render: error: ", 0), 0u) << err;
    EXPECT_NE(err.find(message), std::string::npos) << name << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  const std::string one = folderWith("one", identity);
  ASSERT_EQ(run("cfear_render", one, &err), 0) << err;
  EXPECT_EQ(err.find("WARN"), std::string::npos) << err;
  EXPECT_EQ(err.find("ERR"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(fs::path(one) / "trajectory.png"));
  // A skipped figure is said, with why, in one line (issue 25: drift.png was left out silently).
  const auto told = cfear::test::runTool("cfear_render", one, /*no_display=*/true);
  EXPECT_NE(told.out.find("cfear_render: no drift.png: no ground truth (no " + one +
                          "/ground_truth_kitti.txt)\n"),
            std::string::npos)
      << told.out;
  EXPECT_FALSE(fs::exists(fs::path(one) / "drift.png"));
  // A 150 m drive has drift segments of 100 m only: one point per curve of the drift plot,
  // which VTK drew as a line ("Attempted to paint a line with <2 points").
  const fs::path res = dir.path / "res150";
  ASSERT_EQ(run("cfear_odometry", "--simulate urban --length-m 150 --quiet --out " + res.string()),
            0);
  ASSERT_EQ(run("cfear_render", res.string(), &err), 0) << err;
  EXPECT_EQ(err.find("ERR"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(res / "drift.png"));
  EXPECT_EQ(cfear::test::runTool("cfear_render", res.string(), true).out.find("no drift.png"),
            std::string::npos);
  const fs::path short_run = dir.path / "res60";
  ASSERT_EQ(
      run("cfear_odometry", "--simulate urban --length-m 60 --quiet --out " + short_run.string()),
      0);
  const auto short_told = cfear::test::runTool("cfear_render", short_run.string(), true);
  EXPECT_NE(short_told.out.find("cfear_render: no drift.png: the ground-truth path is "),
            std::string::npos)
      << short_told.out;
  EXPECT_NE(short_told.out.find(" m, shorter than the drift metric's first 100 m segment\n"),
            std::string::npos)
      << short_told.out;  // cfear_odometry --render says the same when it draws the figures itself.
  const fs::path rendered = dir.path / "res60r";
  const auto odometry_told = cfear::test::runTool(
      "cfear_odometry",
      "--simulate urban --length-m 60 --quiet --render --out " + rendered.string(), true);
  EXPECT_NE(odometry_told.out.find("cfear_odometry: no drift.png: the ground-truth path is "),
            std::string::npos)
      << odometry_told.out;
  EXPECT_FALSE(fs::exists(rendered / "drift.png"));
}

}  // namespace
