// cfear_study as a user runs it: a study on real scans, and one clear error line for
// everything it cannot do.
#include <gtest/gtest.h>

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
                .find("missing.yaml: cannot read the study file"),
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
}
