// cfear_eval against the datasets as they are (a sequence folder in its own layout, or a root of
// them) and the results folders of cfear_odometry as they are (one, or a folder of them), with
// real ground truth: Boreas applanix/radar_poses.csv and Oxford radar_odometry.csv copied into
// throwaway sequence folders whose scans are empty placeholders (listing the scans and loading
// the ground truth decodes none), and the real oxford_tiny scans run through cfear_odometry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfear/eval/sequence_ground_truth.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/run/run_results.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;
Result evaluate(const std::string& args) { return cfear::test::runTool("cfear_eval", args); }

const std::string kBoreas = "boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv";
const std::string kOxfordLong = "oxford_trajectory_gt/2019-01-10-11-46-21";

// <root>/<name>/applanix/radar_poses.csv (the real file) and radar/<GPSTime>.png placeholders.
fs::path makeBoreasSequence(const fs::path& root, const std::string& name, const std::string& csv) {
  const fs::path folder = root / name;
  fs::create_directories(folder / "applanix");
  fs::create_directories(folder / "radar");
  fs::copy_file(cfear::test::dataPath(csv), folder / "applanix" / "radar_poses.csv");
  std::ifstream in(folder / "applanix" / "radar_poses.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) std::ofstream(folder / "radar" / (line.substr(0, line.find(',')) + ".png"));
  return folder;
}

// An Oxford sequence folder: the real radar.timestamps (less its last scan, which the odometry
// file has no row for) and gt/radar_odometry.csv, and radar/<us>.png placeholders.
fs::path makeOxfordSequence(const fs::path& root) {
  const fs::path folder = root / "2019-01-10-11-46-21";
  fs::create_directories(folder / "gt");
  fs::create_directories(folder / "radar");
  fs::copy_file(cfear::test::dataPath(kOxfordLong + "_radar_odometry.csv"),
                folder / "gt" / "radar_odometry.csv");
  std::ifstream in(cfear::test::dataPath(kOxfordLong + "_radar.timestamps"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  lines.pop_back();
  std::ofstream list(folder / "radar.timestamps");
  for (const auto& l : lines) {
    list << l << '\n';
    std::ofstream(folder / "radar" / (l.substr(0, l.find(' ')) + ".png"));
  }
  return folder;
}

// The ground truth with every position scaled by 1 + s and the rotations kept: a scale drift
// of s. Its ATE is exactly s times the RMS distance from the start; its rotation drift is 0.
cfear::Trajectory scaled(const cfear::Trajectory& gt, double s = 0.01) {
  cfear::Trajectory est = gt;
  for (auto& p : est) p.pose.topRightCorner<3, 1>() *= 1 + s;
  return est;
}

double rmsDistanceFromStart_m(const cfear::Trajectory& gt) {
  double sum = 0;
  for (const auto& p : gt) sum += p.pose.topRightCorner<3, 1>().squaredNorm();
  return std::sqrt(sum / gt.size());
}

// A results folder as cfear_odometry writes it, of the first `n` scans of `gt`.
void writeRun(const fs::path& folder, const cfear::SequenceGroundTruth& gt, std::size_t n,
              std::size_t asked, bool interrupted, double scale_error = 0.01) {
  fs::create_directories(folder);
  cfear::RunResults run;
  run.name = gt.name;
  run.estimate = scaled(cfear::Trajectory(gt.poses.begin(), gt.poses.begin() + n), scale_error);
  run.file_stamps_us.assign(gt.file_stamps_us.begin(), gt.file_stamps_us.begin() + n);
  run.ground_truth = cfear::Trajectory(gt.poses.begin(), gt.poses.begin() + n);
  run.scans_in_input = asked;
  run.interrupted = interrupted;
  cfear::writeRunResults(folder, run);
}

// "| 0.9876 | 0.0000 | 12.345 | ..." : the drift, ATE and RPE cells of a table row.
std::string numbersOf(const std::string& out, const std::string& name) {
  const auto start = out.find("| " + name + " |");
  if (start == std::string::npos) return "row " + name + " missing";
  const std::string row = out.substr(start, out.find('\n', start) - start);
  std::size_t cut = start;  // after the name, poses, path and segments cells
  for (int i = 0; i < 4; ++i) cut = row.find('|', cut - start + 1) + start;
  return row.substr(cut - start);
}

double cell(const std::string& out, const std::string& name, int index) {
  std::istringstream cells(numbersOf(out, name));
  std::string c;
  for (int i = 0; i <= index + 1; ++i) std::getline(cells, c, '|');
  return std::stod(c);
}

TEST(EvalDatasets, BoreasSequenceFolderWithResultsFolder) {
  CFEAR_REQUIRE_DATA(kBoreas);
  cfear::test::TempFolder dir("evalboreas");
  const fs::path seq = makeBoreasSequence(dir.path, "boreas-2021-09-02-11-42", kBoreas);
  const cfear::SequenceGroundTruth gt = cfear::readSequenceGroundTruth(seq.string());
  ASSERT_EQ(gt.poses.size(), 4134u);  // the data README: 4134 frames
  writeRun(dir.path / "run", gt, gt.poses.size(), gt.poses.size(), false);
  const Result r = evaluate("--gt " + seq.string() + " --est " + (dir.path / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| boreas-2021-09-02-11-42 | 4134 |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("partial"), std::string::npos) << r.out;
  // A 1 % scale error: the drift is 1 % of each segment's end-to-end distance, so at most 1 %
  // of its length (0.87 % on these city streets); no rotation drift; ATE 1 % of the RMS
  // distance from the start.
  const double drift = cell(r.out, "boreas-2021-09-02-11-42", 0);
  EXPECT_GT(drift, 0.5);
  EXPECT_LE(drift, 1.0);
  EXPECT_EQ(cell(r.out, "boreas-2021-09-02-11-42", 1), 0.0);
  EXPECT_NEAR(cell(r.out, "boreas-2021-09-02-11-42", 2), 0.01 * rmsDistanceFromStart_m(gt.poses),
              1e-3);
  // The same numbers as the run's own KITTI files, paired line by line.
  const Result files = evaluate("--gt " + (dir.path / "run/ground_truth_kitti.txt").string() +
                                " --est " + (dir.path / "run/trajectory_kitti.txt").string());
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(numbersOf(r.out, "boreas-2021-09-02-11-42"), numbersOf(files.out, "trajectory_kitti"));
  // Against a ground-truth file, a results folder gives its trajectory in that file's format.
  const Result by_file = evaluate("--gt " + (dir.path / "run/ground_truth_kitti.txt").string() +
                                  " --est " + (dir.path / "run").string());
  ASSERT_EQ(by_file.code, 0) << by_file.err;
  EXPECT_EQ(numbersOf(by_file.out, "boreas-2021-09-02-11-42"),
            numbersOf(files.out, "trajectory_kitti"));
  const Result boreas =
      evaluate("--protocol boreas --gt " + seq.string() + " --est " + (dir.path / "run").string());
  ASSERT_EQ(boreas.code, 0) << boreas.err;
  EXPECT_NE(boreas.out.find("mean of sequences"), std::string::npos);
}

TEST(EvalDatasets, InterruptedOrShortRunsPairByFileStampAndArePartial) {
  CFEAR_REQUIRE_DATA(kBoreas);
  cfear::test::TempFolder dir("evalpartial");
  const fs::path seq = makeBoreasSequence(dir.path, "boreas-2021-09-02-11-42", kBoreas);
  const cfear::SequenceGroundTruth gt = cfear::readSequenceGroundTruth(seq.string());
  writeRun(dir.path / "stopped", gt, 1200, gt.poses.size(), true);  // Ctrl-C after 1200 scans
  writeRun(dir.path / "short", gt, 1200, 1200, false);              // --max-scans 1200
  const Result stopped =
      evaluate("--gt " + seq.string() + " --est " + (dir.path / "stopped").string());
  ASSERT_EQ(stopped.code, 0) << stopped.err;
  EXPECT_NE(stopped.out.find("| boreas-2021-09-02-11-42 (partial) | 1200 |"), std::string::npos)
      << stopped.out;
  EXPECT_NE(stopped.out.find("partial: boreas-2021-09-02-11-42: interrupted after 1200 of 4134 "
                             "scans (status.txt); 1200 of the sequence's 4134 scans"),
            std::string::npos)
      << stopped.out;
  const Result shorter =
      evaluate("--gt " + seq.string() + " --est " + (dir.path / "short").string());
  ASSERT_EQ(shorter.code, 0) << shorter.err;
  EXPECT_NE(shorter.out.find("partial: boreas-2021-09-02-11-42: 1200 of the sequence's 4134 "
                             "scans\n"),
            std::string::npos)
      << shorter.out;
  const Result files = evaluate("--gt " + (dir.path / "short/ground_truth_kitti.txt").string() +
                                " --est " + (dir.path / "short/trajectory_kitti.txt").string());
  EXPECT_EQ(numbersOf(stopped.out, "boreas-2021-09-02-11-42 (partial)"),
            numbersOf(files.out, "trajectory_kitti"));
  // A prediction that starts later (scans 1000..2999) pairs with exactly those scans.
  cfear::Trajectory later(gt.poses.begin() + 1000, gt.poses.begin() + 3000);
  const Eigen::Matrix4d first_inv = cfear::rigidInverse(later.front().pose);
  for (auto& p : later) p.pose = first_inv * p.pose;
  cfear::Trajectory prediction = scaled(later);
  for (std::size_t i = 0; i < prediction.size(); ++i)
    prediction[i].timestamp_us = gt.file_stamps_us[1000 + i];
  fs::create_directories(dir.path / "pred");
  cfear::writeTrajectory((dir.path / "pred/boreas-2021-09-02-11-42.txt").string(), prediction,
                         cfear::TrajectoryFormat::kBoreas);
  cfear::writeTrajectory((dir.path / "later_gt.txt").string(), later,
                         cfear::TrajectoryFormat::kKitti);
  cfear::writeTrajectory((dir.path / "later_est.txt").string(), prediction,
                         cfear::TrajectoryFormat::kKitti);
  const Result pred = evaluate("--gt " + seq.string() + " --est " + (dir.path / "pred").string());
  ASSERT_EQ(pred.code, 0) << pred.err;
  const Result pred_files = evaluate("--gt " + (dir.path / "later_gt.txt").string() + " --est " +
                                     (dir.path / "later_est.txt").string());
  EXPECT_EQ(numbersOf(pred.out, "boreas-2021-09-02-11-42 (partial)"),
            numbersOf(pred_files.out, "later_est"));
}

TEST(EvalDatasets, DatasetRootWithResultsFoldersAndPredictions) {
  CFEAR_REQUIRE_DATA(kBoreas);
  cfear::test::TempFolder dir("evalroot");
  const fs::path root = dir.path / "boreas";
  // Two sequences of one real ground truth, told apart by their names and by their estimates'
  // scale errors (1 % and 3 %). (The second Boreas file in the data stamps its rows in ns,
  // not as radar file names in us, so it cannot name placeholder scans.)
  const fs::path a = makeBoreasSequence(root, "boreas-2021-08-05-13-34", kBoreas);
  const fs::path b = makeBoreasSequence(root, "boreas-2021-09-02-11-42", kBoreas);
  const auto gt_a = cfear::readSequenceGroundTruth(a.string());
  const auto gt_b = cfear::readSequenceGroundTruth(b.string());
  // Results folders under any names: they pair by the <sequence>.txt inside.
  writeRun(dir.path / "runs/first", gt_b, gt_b.poses.size(), gt_b.poses.size(), false);
  writeRun(dir.path / "runs/second", gt_a, gt_a.poses.size(), gt_a.poses.size(), false, 0.03);
  const Result runs = evaluate("--gt " + root.string() + " --est " + (dir.path / "runs").string() +
                               " --csv " + (dir.path / "t.csv").string());
  ASSERT_EQ(runs.code, 0) << runs.err;
  const auto row_a = runs.out.find("| boreas-2021-08-05-13-34 | 4134 |");
  const auto row_b = runs.out.find("| boreas-2021-09-02-11-42 | 4134 |");
  ASSERT_NE(row_a, std::string::npos) << runs.out;
  ASSERT_NE(row_b, std::string::npos) << runs.out;
  EXPECT_LT(row_a, row_b);
  EXPECT_NE(runs.out.find("| overall (pooled segments) |"), std::string::npos);
  EXPECT_NEAR(cell(runs.out, "boreas-2021-08-05-13-34", 0),
              3 * cell(runs.out, "boreas-2021-09-02-11-42", 0), 1e-3);
  std::ifstream csv(dir.path / "t.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.substr(header.size() - 8), ",partial");
  // pyboreas predictions: <sequence>.txt, or <sequence>_<extractor>.txt as pyboreas strips it.
  fs::create_directories(dir.path / "pred");
  fs::copy_file(dir.path / "runs/first/boreas-2021-09-02-11-42.txt",
                dir.path / "pred/boreas-2021-09-02-11-42.txt");
  fs::copy_file(dir.path / "runs/second/boreas-2021-08-05-13-34.txt",
                dir.path / "pred/boreas-2021-08-05-13-34_kstrongest.txt");
  const Result pred = evaluate("--gt " + root.string() + " --est " + (dir.path / "pred").string());
  ASSERT_EQ(pred.code, 0) << pred.err;
  EXPECT_EQ(numbersOf(pred.out, "boreas-2021-08-05-13-34"),
            numbersOf(runs.out, "boreas-2021-08-05-13-34"));
  EXPECT_EQ(numbersOf(pred.out, "boreas-2021-09-02-11-42"),
            numbersOf(runs.out, "boreas-2021-09-02-11-42"));
  // One results folder against the root: its sequence only.
  const Result one =
      evaluate("--gt " + root.string() + " --est " + (dir.path / "runs/second").string());
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one.out.find("boreas-2021-09-02-11-42"), std::string::npos) << one.out;
  EXPECT_EQ(numbersOf(one.out, "boreas-2021-08-05-13-34"),
            numbersOf(runs.out, "boreas-2021-08-05-13-34"));
}

// The authors' own Boreas prediction file (pyboreas format) for this sequence, against the
// sequence folder with the real radar_poses.csv: their stamps are 1 us early on many lines and
// still pair with every scan. The figures differ from their published 0.87052 %: their ground
// truth (gt/boreas/) is not radar_poses.csv as pyboreas reads it. In it the vehicle moves 1.17
// deg to the left of the radar's x axis (median over steps above 5 m/s), in radar_poses.csv
// along it (-0.14 deg), so their ground-truth file itself is 1.95 % off the dataset's.
TEST(EvalDatasets, AuthorsBoreasPredictionAgainstTheSequenceFolder) {
  const std::string job = "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_22";
  CFEAR_REQUIRE_DATA(kBoreas);
  CFEAR_REQUIRE_DATA(job + "/est/boreas/boreas-2021-09-02-11-42.txt");
  cfear::test::TempFolder dir("evalauthors");
  const fs::path seq = makeBoreasSequence(dir.path, "boreas-2021-09-02-11-42", kBoreas);
  const Result r =
      evaluate("--gt " + seq.string() + " --est " + cfear::test::dataPath(job + "/est/boreas"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| boreas-2021-09-02-11-42 | 4134 |"), std::string::npos) << r.out;
  EXPECT_NEAR(cell(r.out, "boreas-2021-09-02-11-42", 0), 2.45, 0.01);
  fs::create_directories(dir.path / "authors_gt");
  fs::copy_file(cfear::test::dataPath(job + "/gt/boreas/boreas-2021-09-02-11-4201.txt"),
                dir.path / "authors_gt/boreas-2021-09-02-11-42.txt");
  const Result gt =
      evaluate("--gt " + seq.string() + " --est " + (dir.path / "authors_gt").string());
  ASSERT_EQ(gt.code, 0) << gt.err;
  EXPECT_NEAR(cell(gt.out, "boreas-2021-09-02-11-42", 0), 1.95, 0.01);
  EXPECT_LT(cell(gt.out, "boreas-2021-09-02-11-42", 1), 0.03);  // deg/100m: a frame, not a drift
}

// The seed authors name a sequence's ground truth <sequence>01.txt beside their (and our)
// <sequence>.txt (gt/boreas/ and est/boreas/ of their published runs): the folders pair, and a
// results folder of that sequence pairs with their ground-truth folder (issue 25).
TEST(EvalDatasets, AuthorsGroundTruthNamedSequence01PairsWithOurs) {
  const std::string job = "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_1";
  const std::string name = "boreas-2020-11-26-13-58";
  CFEAR_REQUIRE_DATA(job + "/gt/boreas/" + name + "01.txt");
  const std::string gt = cfear::test::dataPath(job + "/gt/boreas");
  const std::string est = cfear::test::dataPath(job + "/est/boreas");
  const Result folders = evaluate("--gt " + gt + " --est " + est);
  ASSERT_EQ(folders.code, 0) << folders.err;
  EXPECT_NE(folders.out.find("| " + name + " | 4142 |"), std::string::npos) << folders.out;
  // Their result.txt for this job (the KITTI files): 0.79502 %.
  EXPECT_NEAR(cell(folders.out, name, 0), 0.795, 0.005);
  const Result files =
      evaluate("--gt " + gt + "/" + name + "01.txt --est " + est + "/" + name + ".txt");
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(numbersOf(folders.out, name), numbersOf(files.out, name));
  // A results folder of ours holding <sequence>.txt (Boreas format, as cfear_odometry writes).
  cfear::test::TempFolder dir("evalauthors01");
  const fs::path run = dir.path / "run";
  fs::create_directories(run);
  fs::copy_file(est + "/" + name + ".txt", run / (name + ".txt"));
  std::ofstream(run / "status.txt") << "status complete\nscans 4142 of 4142\n";
  const Result ours = evaluate("--gt " + gt + " --est " + run.string());
  ASSERT_EQ(ours.code, 0) << ours.err;
  EXPECT_EQ(numbersOf(ours.out, name), numbersOf(files.out, name));
}

TEST(EvalDatasets, OxfordSequenceFolder) {
  CFEAR_REQUIRE_DATA(kOxfordLong + "_radar_odometry.csv");
  cfear::test::TempFolder dir("evaloxford");
  const fs::path seq = makeOxfordSequence(dir.path);
  const cfear::SequenceGroundTruth gt = cfear::readSequenceGroundTruth(seq.string());
  ASSERT_EQ(gt.poses.size(), 8866u);
  writeRun(dir.path / "run", gt, gt.poses.size(), gt.poses.size(), false);
  const Result r = evaluate("--gt " + seq.string() + " --est " + (dir.path / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  // The data README: 8866 scans, a 9024.6 m path.
  EXPECT_NE(r.out.find("| 2019-01-10-11-46-21 | 8866 | 9024.6 |"), std::string::npos) << r.out;
  const double drift = cell(r.out, "2019-01-10-11-46-21", 0);  // 0.71 % on Oxford's streets
  EXPECT_GT(drift, 0.5);
  EXPECT_LE(drift, 1.0);
  EXPECT_EQ(cell(r.out, "2019-01-10-11-46-21", 1), 0.0);
  EXPECT_NEAR(cell(r.out, "2019-01-10-11-46-21", 2), 0.01 * rmsDistanceFromStart_m(gt.poses), 1e-3);
  const Result files = evaluate("--gt " + (dir.path / "run/ground_truth_kitti.txt").string() +
                                " --est " + (dir.path / "run/trajectory_kitti.txt").string());
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(numbersOf(r.out, "2019-01-10-11-46-21"), numbersOf(files.out, "trajectory_kitti"));
}

TEST(EvalDatasets, RealOxfordScansThroughOdometry) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("evaltiny");
  const fs::path run = dir.path / "res";
  const Result odo = cfear::test::runTool(
      "cfear_odometry", cfear::test::dataPath("oxford_tiny") + " --max-scans 6 --quiet --out " +
                            run.string() + " --preset cfear-3-p2d");
  ASSERT_EQ(odo.code, 0) << odo.err;
  const Result r =
      evaluate("--gt " + cfear::test::dataPath("oxford_tiny") + " --est " + run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| oxford_tiny (partial) | 6 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("partial: oxford_tiny: 6 of the sequence's 11 scans"), std::string::npos);
  const Result files = evaluate("--gt " + (run / "ground_truth_kitti.txt").string() + " --est " +
                                (run / "trajectory_kitti.txt").string());
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(numbersOf(r.out, "oxford_tiny (partial)"), numbersOf(files.out, "trajectory_kitti"));
  EXPECT_LT(cell(r.out, "oxford_tiny (partial)", 2), 0.5);  // ATE over about 10 m of driving
}

TEST(EvalDatasets, BadInputIsOneErrorLine) {
  CFEAR_REQUIRE_DATA(kBoreas);
  cfear::test::TempFolder dir("evaldsbad");
  const fs::path root = dir.path / "root";
  const fs::path seq = makeBoreasSequence(root, "boreas-2021-09-02-11-42", kBoreas);
  const fs::path other = makeBoreasSequence(dir.path, "boreas-2021-08-05-13-34", kBoreas);
  auto gt_other = cfear::readSequenceGroundTruth(other.string());
  for (auto& t : gt_other.file_stamps_us) t += 125000;  // mid-sweep, not file, stamps
  writeRun(dir.path / "runs/other", gt_other, 100, 100, false);
  fs::create_directories(dir.path / "empty_run");
  std::ofstream(dir.path / "empty_run/status.txt") << "status complete\nscans 0 of 0\n";
  fs::create_directories(dir.path / "odd");
  std::ofstream(dir.path / "odd/notes.md") << "nothing\n";
  fs::create_directories(dir.path / "no_gt/radar");
  std::ofstream(dir.path / "no_gt/radar/1630597331060160.png");
  fs::create_directories(dir.path / "bad_status");
  fs::copy_file(dir.path / "runs/other/trajectory_kitti.txt",
                dir.path / "bad_status/trajectory_kitti.txt");
  std::ofstream(dir.path / "bad_status/status.txt") << "status maybe\n";
  const std::string kitti = (dir.path / "runs/other/trajectory_kitti.txt").string();
  const std::string run_other = (dir.path / "runs/other").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--gt " + (dir.path / "odd").string() + " --est " + run_other,
            "odd: not a dataset sequence folder"},
           {"--gt " + seq.string() + " --est " + (dir.path / "empty_run").string(),
            "empty_run: a results folder without a trajectory"},
           {"--gt " + root.string() + " --est " + run_other,
            "other: sequence 'boreas-2021-08-05-13-34' is not in --gt"},
           {"--gt " + root.string() + " --est " + (dir.path / "runs").string(),
            "other: sequence 'boreas-2021-08-05-13-34' is not in --gt"},
           {"--gt " + seq.string() + " --est " + run_other,
            "boreas-2021-08-05-13-34.txt: pose 1 is stamped"},
           {"--gt " + seq.string() + " --est " + kitti,
            "trajectory_kitti.txt: 100 poses but " + seq.string() + " has 4134 scans"},
           {"--gt " + (dir.path / "no_gt").string() + " --est " + kitti,
            "no_gt: the boreas sequence has no ground truth"},
           {"--gt " + seq.string() + " --est " + (dir.path / "bad_status").string(),
            "status.txt: expected 'status complete' or 'status interrupted'"},
           {"--gt " + kitti + " --est " + (dir.path / "runs").string(),
            "--gt must be a dataset root"},
       }) {
    const Result r = evaluate(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.err.rfind("cfear_eval: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
