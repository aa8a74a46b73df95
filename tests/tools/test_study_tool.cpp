// cfear_study as a user runs it: a study on real scans, and one clear error line for
// everything it cannot do.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::runTool;

namespace {

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The error line, which must be the whole of standard error.
std::string errorLine(const cfear::test::ToolResult& r) {
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  return r.err;
}

}  // namespace

TEST(StudyTool, RunsAStudyOnRealOxfordAndRadiateScans) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  CFEAR_REQUIRE_DATA("radiate_tiny_foggy");
  cfear::test::TempFolder dir("study_tool");
  write(dir.path / "s.yaml",
        "study: real\nsequences:\n  - dataset: oxford\n    root: " +
            cfear::test::dataPath("oxford_tiny") +
            "\n  - dataset: radiate\n    root: " + cfear::test::dataPath("radiate_tiny_foggy") +
            "\npresets: [cfear-3-p2d]\ngrid:\n  max_keyframes: [2, 4]\n");
  const std::string study = (dir.path / "s.yaml").string();
  const auto plan = runTool("cfear_study", "plan " + study);
  ASSERT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(plan.out.find("2 sequences x 2 settings = 4 jobs in 2 tasks"), std::string::npos)
      << plan.out;
  EXPECT_NE(plan.out.find("| oxford_tiny | oxford | 11 |"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("| radiate_tiny_foggy | radiate | 18 |"), std::string::npos) << plan.out;
  const auto run = runTool("cfear_study", "run " + study + " --jobs 2 --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("2 tasks, 4 jobs run, 0 already complete, 0 failed"), std::string::npos);
  const fs::path job = dir.path / "results/real/jobs/oxford_tiny/cfear-3-p2d+max_keyframes=4";
  EXPECT_TRUE(fs::exists(job / "oxford_tiny.txt"));
  EXPECT_TRUE(fs::exists(job / "ground_truth_kitti.txt"));  // Oxford has ground truth
  EXPECT_FALSE(fs::exists(dir.path / "results/real/jobs/radiate_tiny_foggy/"
                                     "cfear-3-p2d+max_keyframes=4/ground_truth_kitti.txt"));
  const auto report = runTool("cfear_study", "report " + study + " --no-figures");
  ASSERT_EQ(report.code, 0) << report.err;
  // 11 scans are 12 m: no drift, but ATE and RPE; RADIATE has no ground truth at all.
  EXPECT_NE(report.out.find("| oxford | oxford_tiny | cfear-3-p2d+max_keyframes=4 | 11 |"),
            std::string::npos)
      << report.out;
  EXPECT_NE(report.out.find("| radiate | radiate_tiny_foggy | cfear-3-p2d+max_keyframes=2 | 18 | "
                            "n/a | n/a | n/a | n/a | n/a | n/a |"),
            std::string::npos)
      << report.out;
  EXPECT_TRUE(fs::exists(dir.path / "results/real/report/pyboreas/cfear-3-p2d+max_keyframes=2/"
                                    "radiate_tiny_foggy.txt"));
}

TEST(StudyTool, BadInputIsOneErrorLine) {
  cfear::test::TempFolder dir("study_bad");
  const std::string study = (dir.path / "s.yaml").string();
  write(study, "study: bad\nsequences:\n  - dataset: sim\n    take: [sim:urban:200]\n");
  EXPECT_NE(errorLine(runTool("cfear_study", "plan " + dir.str() + "/missing.yaml"))
                .find("missing.yaml: cannot open the study file (no such file)"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "launch " + study)).find("unknown command 'launch'"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "run " + study + " --task 5")).find("has 1 tasks"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "run " + study + " --jobs 0")).find("--jobs"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "submit " + study)).find("--slurm or --parallel"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "run " + study + " -- --partition=x"))
                .find("after -- are for submit only"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "report " + study)).find("no job has complete"),
            std::string::npos);
  EXPECT_NE(errorLine(runTool("cfear_study", "report " + dir.str())).find("--report"),
            std::string::npos);  // not a study's results folder: where would the report go?
  EXPECT_NE(
      errorLine(runTool("cfear_study", "report " + dir.str() + " --report " + dir.str() + "/r"))
          .find("holds no job folder"),
      std::string::npos);
  write(study,
        "study: bad\nsequences:\n  - dataset: sim\n    take: [sim:urban:200]\ngrid:\n"
        "  z_min: [-5]\n");
  EXPECT_NE(errorLine(runTool("cfear_study", "plan " + study)).find("z_min"), std::string::npos);
  // Ranges of whole numbers make folder names ("10", not %.1g's "1e+01").
  write(study,
        "study: ranges\nmax_scans: 3\nsequences:\n  - dataset: sim\n    take: [sim:urban:200]\n"
        "grid:\n  max_keyframes: {from: 2, to: 10, step: 2}\n");
  const auto planned = runTool("cfear_study", "plan " + study);
  EXPECT_EQ(planned.code, 0) << planned.err;
  EXPECT_NE(planned.out.find("max_keyframes=10"), std::string::npos) << planned.out;
}

// Each job of a task keeps its scans.csv open while the settings run in lockstep: with a
// hard limit of 80 open files, 200 settings in one task failed job by job ("scans.csv: cannot
// create file", no reason). Now the task is refused up front, saying what to change.
TEST(StudyTool, ATaskOverTheOpenFileLimitIsRefusedSayingWhy) {
  cfear::test::TempFolder dir("study_files");
  const std::string study = (dir.path / "s.yaml").string();
  write(study,
        "study: files\nmax_scans: 2\nsettings_per_task: 1000\nsequences:\n  - dataset: sim\n"
        "    take: [sim:urban:200]\npresets: [cfear-3, cfear-3-p2d]\n"
        "grid:\n  max_keyframes: {from: 1, to: 100, step: 1}\n");
  const std::string log = (dir.path / "err").string();
  const std::string command = "(ulimit -Sn 80 && ulimit -Hn 80 && exec " +
                              std::string(CFEAR_TOOLS_DIR) + "/cfear_study run " + study +
                              " --out " + dir.str() + "/out --quiet) > /dev/null 2> " + log;
  EXPECT_NE(std::system(command.c_str()), 0);
  std::ifstream in(log);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("runs 200 settings in lockstep, each with a file open, over the limit of 80 "
                     "open files (ulimit -n); set settings_per_task to at most 16"),
            std::string::npos)
      << err;
}
