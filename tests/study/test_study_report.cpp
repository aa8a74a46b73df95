// The study report's means on jobs whose figures are known: a setting run on three sequences,
// one long enough for a drift, one with ground truth but shorter than the first 100 m segment,
// one without ground truth (RADIATE). Each mean is over the sequences that have its figure, and
// the report says which were left out of which, for the reason that applies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfear/study/study_report.h"
#include "cfear/study/study_results.h"
#include "test_data.h"

namespace {

using cfear::study::JobResult;

JobResult job(const std::string& sequence, bool ground_truth, double drift_percent, double ate_m) {
  JobResult j;
  j.dataset = "oxford";
  j.sequence = sequence;
  j.setting = "cfear-3-p2d";
  j.preset = "cfear-3-p2d";
  j.poses = 100;
  j.has_ground_truth = ground_truth;
  if (drift_percent >= 0) {
    j.drift.segments.push_back({0, 100, drift_percent / 100, 0.001});
    j.drift.translation_percent = drift_percent;
    j.drift.rotation_deg_per_100m = 0.1;
  }
  j.errors.ate_rmse_m = ate_m;
  j.median_ms = 10;
  return j;
}

TEST(StudyReport, EachMeanIsOverTheSequencesThatHaveItsFigure) {
  const std::vector<JobResult> jobs = {job("long", true, 2.0, 1.0), job("short", true, -1, 3.0),
                                       job("no-truth", false, -1, 0.0)};
  const auto rows = cfear::study::summarise(jobs);
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  EXPECT_EQ(r.sequences, 3u);
  EXPECT_EQ(r.with_ground_truth, 2u);
  EXPECT_EQ(r.with_drift, 1u);
  EXPECT_DOUBLE_EQ(r.drift_percent, 2.0);  // the long sequence's alone
  EXPECT_DOUBLE_EQ(r.ate_m, 2.0);          // (1 + 3) / 2: both sequences with ground truth
  const std::string md = cfear::study::reportMarkdown(jobs, {false, "t", {}});
  EXPECT_NE(md.find("shorter than the first 100 m segment have no drift and are left out of its "
                    "mean (cfear-3-p2d: 1 of 3)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("without ground truth have no drift or ATE and are left out of their means "
                    "(cfear-3-p2d: 1 of 3)"),
            std::string::npos)
      << md;
}

TEST(StudyReport, ASettingWithoutGroundTruthSaysSoAndNotThatItIsShort) {
  const std::vector<JobResult> jobs = {job("a", false, -1, 0.0), job("b", false, -1, 0.0)};
  const std::string md = cfear::study::reportMarkdown(jobs, {false, "t", {}});
  EXPECT_EQ(md.find("shorter than the first 100 m"), std::string::npos) << md;
  EXPECT_NE(md.find("without ground truth"), std::string::npos) << md;
}

// A results folder may come from anywhere: what its job.txt says becomes folder and file
// names of the report (pyboreas/<setting>/<sequence>.txt) and fields of its tables. A setting
// "/an/absolute/path" made the report write outside its folder; now the job is refused.
TEST(StudyReport, AJobFileCannotNameAPathOutsideTheReport) {
  const cfear::test::TempFolder dir("jobtxt");
  const auto refusal = [&](const std::string& key, const std::string& value) {
    std::ofstream job(dir.path / "job.txt");
    job << "study s\n";
    for (const std::string k : {"dataset", "sequence", "setting", "preset"})
      job << k << " " << (k == key ? value : std::string("plain")) << "\n";
    job.close();
    return cfear::test::errorOf([&] { cfear::study::readJobFolder(dir.path.string()); });
  };
  for (const std::string bad : {"/an/absolute/path", "..", "a/../../b", "x,y", "a|b"}) {
    EXPECT_NE(refusal("setting", bad).find("must be one folder name"), std::string::npos) << bad;
    EXPECT_NE(refusal("sequence", bad).find("must be one folder name"), std::string::npos) << bad;
  }
  EXPECT_NE(refusal("dataset", "../x").find("job.txt: the dataset"), std::string::npos);
}

}  // namespace
