// The <sequence>.txt that cfear_odometry writes is a prediction file of the Boreas 2-D (radar)
// odometry benchmark exactly as pyboreas' evaluation reads it (pyboreas/utils/odometry.py, read
// for this test in the utiasASRL/pyboreas repository):
//  - eval/odometry.py lists every "*.txt" of the predictions folder as a sequence and strips
//    anything from the first '_' to find its ground truth <root>/<sequence>/applanix/
//    radar_poses.csv;
//  - read_traj_file splits each line on whitespace: int(first token) is the time in us, the
//    12 numbers after it the top 3x4 rows of T_rk_r0 (the first line the identity);
//  - compute_kitti_metrics pairs line k with row k of radar_poses.csv (no time check), whose
//    GPSTime is the radar scan's file name, and compares segment motions
//    T_k T_j^-1 of the predictions with those of the ground truth T_vk_i = T_iv^-1, where
//    for dim 2 T_iv has (easting, northing, 0) and roll and pitch rounded to multiples of pi.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/run/run_results.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

const std::string kBoreas = "boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv";

// pyboreas' ground truth for the 2-D benchmark (read_traj_file_gt with dim 2), T_vk_i.
Eigen::Matrix4d pyboreasGroundTruth(cfear::BoreasPoseRow row) {
  row.roll = std::round(row.roll / cfear::kPi) * cfear::kPi;
  row.pitch = std::round(row.pitch / cfear::kPi) * cfear::kPi;
  row.altitude = 0;
  return cfear::boreasEnuPose(row).inverse();
}

struct PredictionLine {
  std::string stamp;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
};

// As read_traj_file: whitespace-split, the stamp token, then 12 floats row by row.
std::vector<PredictionLine> readAsPyboreas(const fs::path& file) {
  std::vector<PredictionLine> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream tokens(line);
    PredictionLine p;
    tokens >> p.stamp;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) tokens >> p.T(r, c);
    EXPECT_TRUE(tokens) << line;
    lines.push_back(p);
  }
  return lines;
}

double translationError_m(const Eigen::Matrix4d& gt_j, const Eigen::Matrix4d& gt_k,
                          const Eigen::Matrix4d& pred_j, const Eigen::Matrix4d& pred_k) {
  const Eigen::Matrix4d error = (gt_k * gt_j.inverse()) * (pred_k * pred_j.inverse()).inverse();
  return error.topRightCorner<3, 1>().norm();
}

TEST(BoreasPredictionFile, IsWhatPyboreasReads) {
  CFEAR_REQUIRE_DATA(kBoreas);
  const auto rows = cfear::readBoreasRadarPoses(cfear::test::dataPath(kBoreas));
  ASSERT_EQ(rows.size(), 4134u);
  std::vector<Eigen::Matrix4d> gt;
  cfear::RunResults run;
  run.name = "boreas-2021-09-02-11-42";
  for (const auto& row : rows) gt.push_back(pyboreasGroundTruth(row));
  // An estimate that is the ground truth, as a run holds it: T_r0_rk, scan 0 at identity.
  for (std::size_t k = 0; k < rows.size(); ++k) {
    run.estimate.push_back({rows[k].gps_time_us, gt[0] * gt[k].inverse()});
    run.file_stamps_us.push_back(rows[k].gps_time_us);  // radar/<GPSTime>.png
  }
  run.scans_in_input = rows.size();
  cfear::test::TempFolder dir("pyboreas");
  cfear::writeRunResults(dir.path, run);
  EXPECT_EQ(run.name.find('_'), std::string::npos);  // pyboreas would cut the name there
  const auto lines = readAsPyboreas(dir.path / (run.name + ".txt"));
  ASSERT_EQ(lines.size(), rows.size());  // one line per radar_poses.csv row, in its order
  for (std::size_t k = 0; k < lines.size(); ++k) {
    ASSERT_TRUE(std::all_of(lines[k].stamp.begin(), lines[k].stamp.end(), ::isdigit));
    ASSERT_EQ(std::stoll(lines[k].stamp), rows[k].gps_time_us) << k;
    // T_rk_r0, the benchmark's convention (odometry.md: "the kth row will be T_rk_r0").
    ASSERT_LT((lines[k].T - gt[k] * gt[0].inverse()).cwiseAbs().maxCoeff(), 1e-6) << k;
  }
  EXPECT_LT((lines[0].T - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  // pyboreas' segment errors are then those of the ground truth itself, while the same file
  // written without the inversion (T_r0_rk) would be metres off.
  double ours = 0, uninverted = 0;
  for (std::size_t j = 0; j + 400 < lines.size(); j += 400) {
    ours = std::max(ours, translationError_m(gt[j], gt[j + 400], lines[j].T, lines[j + 400].T));
    uninverted = std::max(uninverted, translationError_m(gt[j], gt[j + 400], lines[j].T.inverse(),
                                                         lines[j + 400].T.inverse()));
  }
  EXPECT_LT(ours, 1e-6);
  EXPECT_GT(uninverted, 10.0);
}

}  // namespace
