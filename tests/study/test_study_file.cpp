// Study files: what they accept, what they refuse (with the file and line), and the jobs a
// grid expands into.
#include <gtest/gtest.h>

#include <filesystem>

#include "cfear/error.h"
#include "cfear/study/cluster_submit.h"
#include "cfear/study/study_plan.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::study::parseStudyText;
using cfear::test::errorOf;

namespace {

const char* kGrid = R"(study: grid
max_scans: 50
sequences:
  - dataset: sim
    take: [sim:urban:500, sim:highway:800]
    seeds: [7, 9]
presets: [cfear-3-p2d, cfear-3]
grid:
  max_keyframes: [1, 4]
  k: {from: 8, to: 16, step: 4}
)";

}  // namespace

TEST(StudyFile, GridExpandsToEveryPresetTimesEveryCombination) {
  const auto study = parseStudyText(kGrid, "/tmp/study/grid.yaml");
  EXPECT_EQ(study.output, "/tmp/study/results/grid");  // beside the study file
  EXPECT_EQ(study.max_scans, 50u);
  ASSERT_EQ(study.grid.size(), 2u);
  EXPECT_EQ(study.grid[1].values, (std::vector<std::string>{"8", "12", "16"}));
  const auto plan = cfear::study::planStudy(study);
  EXPECT_EQ(plan.settings.size(), 2u * 2u * 3u);
  EXPECT_EQ(plan.sequences.size(), 4u);  // two drives x two seeds
  EXPECT_EQ(plan.jobCount(), 48u);
  EXPECT_EQ(plan.tasks.size(), 4u);  // one per sequence: all its settings in lockstep
  EXPECT_EQ(plan.settings.front().name(), "cfear-3-p2d+max_keyframes=1+k=8");
  EXPECT_EQ(plan.settings.back().name(), "cfear-3+max_keyframes=4+k=16");
  EXPECT_EQ(plan.sequences[1].label, "sim_urban_500m_seed9");
  EXPECT_EQ(plan.jobFolder(1, 0), fs::path("/tmp/study/results/grid/jobs/sim_urban_500m_seed9/"
                                           "cfear-3-p2d+max_keyframes=1+k=8"));
  // And its configuration is the preset with the grid's values.
  const auto config = cfear::study::settingConfig(plan.settings[5], cfear::DatasetKind::kOxford);
  EXPECT_EQ(config.max_keyframes, 4);
  EXPECT_EQ(config.filter.k, 16);
}

TEST(StudyFile, SettingsPerTaskSplitsASequencesSettings) {
  std::string text = kGrid;
  text.insert(text.find("sequences:"), "settings_per_task: 5\n");
  const auto plan = cfear::study::planStudy(parseStudyText(text, "/tmp/s.yaml"));
  ASSERT_EQ(plan.tasks.size(), 4u * 3u);  // 12 settings in tasks of 5, 5, 2
  EXPECT_EQ(plan.tasks[2].settings.size(), 2u);
  EXPECT_EQ(plan.tasks[3].sequence, 1u);
}

TEST(StudyFile, SlurmScriptIsAnArrayOfThePendingTasksAsRanges) {
  const auto plan = cfear::study::planStudy(parseStudyText(kGrid, "/tmp/study/grid.yaml"));
  const std::string script =
      cfear::study::slurmScript(plan, "/opt/cfear/bin/cfear_study", {0, 1, 2, 5, 7, 8}, true);
  EXPECT_NE(script.find("\n#SBATCH --array=0-2,5,7-8\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=/tmp/study/results/grid/slurm/task-%a.out\n"),
            std::string::npos);
  EXPECT_NE(
      script.find("exec '/opt/cfear/bin/cfear_study' run '/tmp/study/grid.yaml' --out "
                  "'/tmp/study/results/grid' --task \"$SLURM_ARRAY_TASK_ID\" --quiet --force\n"),
      std::string::npos)
      << script;
  const auto spaced = cfear::study::planStudy(parseStudyText(kGrid, "/tmp/my study/grid.yaml"));
  EXPECT_NE(cfear::test::errorOf([&] {
              cfear::study::slurmScript(spaced, "/b", {0});
            }).find("may not hold a space"),
            std::string::npos);
}

TEST(StudyFile, RangesStepToTheirEndWithoutRoundingNoise) {
  const auto s = parseStudyText(
      "study: r\nsequences:\n  - dataset: sim\n    take: sim:urban\ngrid:\n"
      "  grid_resolution_m: {from: 2.5, to: 3.5, step: 0.1}\n",
      "/tmp/r.yaml");
  ASSERT_EQ(s.grid[0].values.size(), 11u);
  EXPECT_EQ(s.grid[0].values[3], "2.8");
  EXPECT_EQ(s.grid[0].values.back(), "3.5");
  const auto t = parseStudyText(
      "study: r\nsequences:\n  - dataset: sim\n    take: sim:urban\ngrid:\n"
      "  keyframe_distance_m: {from: 0.1, to: 0.5, step: 0.1}\n",
      "/tmp/r.yaml");  // 0.1 + 2 * 0.1 is 0.30000000000000004 in binary
  EXPECT_EQ(t.grid[0].values, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));
}

TEST(StudyFile, RefusesWhatItCannotUseNamingFileAndLine) {
  const auto error = [](const std::string& text) {
    return errorOf([&] { cfear::study::planStudy(parseStudyText(text, "/tmp/bad.yaml")); });
  };
  const std::string head = "study: b\nsequences:\n  - dataset: sim\n    take: [sim:urban]\n";
  EXPECT_NE(error(head + "grid:\n  max_keyframe: [1, 2]\n").find("max_keyframe"),
            std::string::npos);
  EXPECT_NE(error(head + "grid:\n  max_keyframes: [0]\n").find("max_keyframes"),
            std::string::npos);  // outside its range, found before any work
  EXPECT_NE(error(head + "grid:\n  max_keyframes: [2, 2]\n").find("/tmp/bad.yaml:6"),
            std::string::npos);
  EXPECT_NE(
      error(head + "gird:\n  max_keyframes: [1]\n").find("/tmp/bad.yaml:5: unknown key 'gird'"),
      std::string::npos);
  EXPECT_NE(error(head + "grid:\n  k: {from: 16, to: 8, step: 4}\n").find("ends before"),
            std::string::npos);
  EXPECT_NE(error(head + "max_scans: -3\n").find("whole number"), std::string::npos);
  EXPECT_NE(error(head + "grid:\n  keyframe_distance_m: [1.5, 1.50]\n")
                .find("are the same configuration"),
            std::string::npos);
  EXPECT_NE(error(head + "presets: [cfear-3-p2d]\ngrid:\n  max_keyframes: [4, 5]\n  "
                         "grid_resolution_m: [3, 3.0]\n")
                .find("same configuration"),
            std::string::npos);
  EXPECT_NE(error(head + "presets: [cfear-9]\n").find("cfear-9"), std::string::npos);
  EXPECT_NE(error("study: b\nsequences:\n  - dataset: boreas\n").find("needs 'root'"),
            std::string::npos);
  EXPECT_NE(error("study: b\nsequences:\n  - dataset: sim\n    take: [sim:urban, sim:urban]\n")
                .find("both named 'sim_urban_2000m'"),
            std::string::npos);
  EXPECT_NE(error("study: b\nsequences: [\n").find("/tmp/bad.yaml:"), std::string::npos);
  EXPECT_NE(error("").find("empty"), std::string::npos);
  EXPECT_NE(
      error("study: a/b\nsequences:\n  - dataset: sim\n    take: sim:urban\n").find("study name"),
      std::string::npos);
}

TEST(StudyFile, FindsSequencesInADatasetRootByNamePatternAndSplit) {
  if (!cfear::test::haveData("oxford_tiny")) GTEST_SKIP() << "../shared/data/oxford_tiny is absent";
  // A dataset root of two Oxford sequences (links to the real one, nothing copied).
  cfear::test::TempFolder root("study_root");
  fs::create_directory_symlink(cfear::test::dataPath("oxford_tiny"),
                               root.path / "2019-01-10-14-36-48-radar-oxford-10k");
  for (const auto& name : cfear::study::trainingSequences("oxford"))
    fs::create_directory_symlink(cfear::test::dataPath("oxford_tiny"), root.path / name);
  fs::create_directory(root.path / "notes");  // not a sequence: ignored
  const auto plan = [&](const std::string& take) {
    return cfear::study::planStudy(
        parseStudyText("study: o\nsequences:\n  - dataset: oxford\n    root: " + root.str() +
                           "\n    take: " + take + "\n",
                       (root.path / "o.yaml").string()));
  };
  EXPECT_EQ(plan("all").sequences.size(), 9u);
  EXPECT_EQ(plan("all").sequences[0].label, "2019-01-10-11-46-21-radar-oxford-10k");  // sorted
  EXPECT_EQ(plan("\"*14-36*\"").sequences.size(), 1u);
  EXPECT_EQ(plan("[\"*14-36*\", 2019-01-10-12-32-52-radar-oxford-10k]").sequences.size(), 2u);
  // The seed's Oxford training split: 8 sequences, not the sample sequence 14-36-48.
  const auto train = plan("train").sequences;
  ASSERT_EQ(train.size(), 8u);
  for (const auto& s : train) EXPECT_EQ(s.label.find("14-36-48"), std::string::npos);
  fs::remove(root.path / "2019-01-18-15-20-12-radar-oxford-10k");
  EXPECT_NE(
      errorOf([&] { plan("train"); }).find("'2019-01-18-15-20-12-radar-oxford-10k' matches no"),
      std::string::npos);
  EXPECT_NE(errorOf([&] { plan("[2019-02-*]"); }).find("matches no oxford sequence"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              cfear::study::planStudy(parseStudyText(
                  "study: o\nsequences:\n  - dataset: boreas\n    root: " + root.str() + "\n",
                  "/tmp/o.yaml"));
            }).find("holds no boreas sequence folder"),
            std::string::npos);
  // A root that is itself a sequence is that one sequence.
  const auto one = cfear::study::planStudy(
      parseStudyText("study: o\nsequences:\n  - dataset: oxford\n    root: " +
                         cfear::test::dataPath("oxford_tiny") + "\n",
                     "/tmp/o.yaml"));
  ASSERT_EQ(one.sequences.size(), 1u);
  EXPECT_EQ(one.sequences[0].label, "oxford_tiny");
  EXPECT_EQ(cfear::study::trainingSequences("boreas").size(), 23u);
  EXPECT_EQ(cfear::study::trainingSequences("mulran").size(), 8u);
}
