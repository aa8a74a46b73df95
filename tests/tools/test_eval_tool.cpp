// cfear_eval end to end: the authors' published figures from their own trajectories, both
// protocols, pairing by timestamp, and one clear error line for each kind of bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cfear/io/trajectory_io.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;
Result evaluate(const std::string& args) { return cfear::test::runTool("cfear_eval", args); }

const std::string kOxford = "cfear_eval_oracle/oxford_cfear-3-p2d_job1";

TEST(EvalTool, ReproducesTheAuthorsOxfordFigures) {
  CFEAR_REQUIRE_DATA(kOxford);
  cfear::test::TempFolder dir("eval");
  const std::string csv = (dir.path / "r.csv").string();
  const Result r = evaluate("--gt " + cfear::test::dataPath(kOxford + "/gt") + " --est " +
                            cfear::test::dataPath(kOxford + "/est") + " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.err;
  // result.txt: Trans.err.(%) 1.17769, Rot.err.(deg/100m) 0.43857, ATE 48.06191 m.
  EXPECT_NE(r.out.find("| 01 | 8617 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 1.1777 | 0.4386 | 48.062 |"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("sequence,poses,path_m,segments,translation_percent", 0), 0u);
  // To the digits of result.txt (1.17769, 0.43857, 48.06191; the CSV had 6 significant digits),
  // and the RPE deviations it prints too.
  std::string row;
  std::getline(in, row);
  std::vector<double> fields;
  std::stringstream cells(row);
  for (std::string cell; std::getline(cells, cell, ',');)
    fields.push_back(cell.empty() ? -1 : std::strtod(cell.c_str(), nullptr));
  ASSERT_GE(fields.size(), 11u) << row;
  const double printed[][2] = {{fields[4], 1.17769}, {fields[5], 0.43857}, {fields[6], 48.06191},
                               {fields[7], 0.04878}, {fields[8], 0.67538}, {fields[9], 0.03855},
                               {fields[10], 0.89165}};
  for (const auto& [ours, theirs] : printed)  // result.txt's 5 decimals, rounded from ours
    EXPECT_NEAR(ours, theirs, 5e-6) << row;
  EXPECT_NE(header.find("rpe_std_m,rpe_std_deg"), std::string::npos) << header;
  // The Boreas protocol (every 4th frame, 2-D) gives a figure of the same size.
  const Result b =
      evaluate("--protocol boreas --gt " + cfear::test::dataPath(kOxford + "/gt/01.txt") +
               " --est " + cfear::test::dataPath(kOxford + "/est/01.txt"));
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.out.find("mean of sequences"), std::string::npos);
}

TEST(EvalTool, PairsByTimestamp) {
  CFEAR_REQUIRE_DATA(kOxford);
  cfear::test::TempFolder dir("evaltime");
  auto gt = cfear::readTrajectory(cfear::test::dataPath(kOxford + "/gt/01.txt"),
                                  cfear::TrajectoryFormat::kKitti);
  auto est = cfear::readTrajectory(cfear::test::dataPath(kOxford + "/est/01.txt"),
                                   cfear::TrajectoryFormat::kKitti);
  for (std::size_t i = 0; i < gt.size(); ++i) {
    gt[i].timestamp_us = 100000000 + 250000 * static_cast<std::int64_t>(i);
    est[i].timestamp_us = gt[i].timestamp_us + 300;  // e.g. mid-sweep against file stamps
  }
  // Ground truth with 100 extra poses at the start: pairing by time must skip them.
  cfear::Trajectory longer_gt;
  for (int i = 100; i > 0; --i) longer_gt.push_back({gt[0].timestamp_us - 250000 * i, gt[0].pose});
  longer_gt.insert(longer_gt.end(), gt.begin(), gt.end());
  // The Boreas format keeps the files' rounded (non-orthonormal) rotations exactly; TUM's
  // quaternions would orthonormalise them and shift the rotation error by 5 %.
  cfear::writeTrajectory((dir.path / "gt.txt").string(), longer_gt,
                         cfear::TrajectoryFormat::kBoreas);
  cfear::writeTrajectory((dir.path / "est.txt").string(), est, cfear::TrajectoryFormat::kBoreas);
  const Result r = evaluate("--gt " + (dir.path / "gt.txt").string() + " --est " +
                            (dir.path / "est.txt").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| 1.1777 | 0.4386 |"), std::string::npos) << r.out;
}

TEST(EvalTool, BadInputIsOneErrorLine) {
  CFEAR_REQUIRE_DATA(kOxford);
  cfear::test::TempFolder dir("evalbad");
  const std::string gt = cfear::test::dataPath(kOxford + "/gt/01.txt");
  auto poses = cfear::readTrajectory(gt, cfear::TrajectoryFormat::kKitti);
  const std::string shorter = (dir.path / "short.txt").string();
  cfear::writeTrajectory(shorter, cfear::Trajectory(poses.begin(), poses.begin() + 500),
                         cfear::TrajectoryFormat::kKitti);
  const std::string tiny = (dir.path / "tiny.txt").string();  // 10 poses: a few metres
  cfear::writeTrajectory(tiny, cfear::Trajectory(poses.begin(), poses.begin() + 10),
                         cfear::TrajectoryFormat::kKitti);
  const std::string empty = (dir.path / "empty.txt").string();
  std::ofstream(empty).close();
  const std::string nan = (dir.path / "nan.txt").string();
  std::ofstream(nan) << "1 0 0 nan 0 1 0 0 0 0 1 0\n";
  cfear::Trajectory a, b;
  for (int i = 0; i < 10; ++i) {
    a.push_back({1000000LL * i, poses[i].pose});
    b.push_back({1000000LL * i + 400000, poses[i].pose});
  }
  const std::string ta = (dir.path / "a.tum").string(), tb = (dir.path / "b.tum").string();
  cfear::writeTrajectory(ta, a, cfear::TrajectoryFormat::kTum);
  cfear::writeTrajectory(tb, b, cfear::TrajectoryFormat::kTum);
  // A sequence shorter than the first 100 m segment has no drift, but ATE and RPE (here 0:
  // the estimate is the ground truth); it used to be refused.
  const Result short_one = evaluate("--gt " + tiny + " --est " + tiny);
  EXPECT_EQ(short_one.code, 0) << short_one.err;
  EXPECT_NE(short_one.out.find("| 0 | n/a | n/a | 0.000 | 0.0000 | 0.0000 |"), std::string::npos)
      << short_one.out;
  EXPECT_NE(short_one.out.find("n/a: the ground-truth path is shorter than the first 100 m"),
            std::string::npos);
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--gt " + gt + " --est " + shorter, "500 poses but the ground truth"},
           {"--gt " + gt + " --est " + nan, "nan.txt:1: 'nan' is not a finite number"},
           {"--gt " + gt + " --est " + (dir.path / "none.txt").string(),
            "none.txt: trajectory file not found"},
           {"--gt " + ta + " --est " + tb, "has no ground-truth pose within"},
           {"--gt " + gt + " --est " + gt + " --protocol euroc", "unknown protocol 'euroc'"},
           {"--est " + gt, "expected --gt and --est"},
           {"--gt " + empty + " --est " + empty + " --format kitti", "no poses to evaluate"},
       }) {
    const Result r = evaluate(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.err.rfind("cfear_eval: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
