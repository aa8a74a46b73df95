// Study files: what they accept, what they refuse (with the file and line), and the jobs a
// grid expands into.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cfear/datasets/bag_writer.h"
#include "cfear/datasets/scan_sequence.h"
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
  EXPECT_NE(
      cfear::test::errorOf([&] { cfear::study::slurmScript(spaced, "/b", {0}); }).find("a space"),
      std::string::npos);
}

// Nothing of a study file may reach the shell that runs the Slurm script: a newline in the
// output would end the #SBATCH comment and run the rest (an output of
// "out\ntouch${IFS}/some/path;#" ran touch), and the words of the exec line are quoted. The
// script is run here with a stand-in for cfear_study that records its arguments.
TEST(StudyFile, SlurmScriptRunsNothingAStudyFileSays) {
  const fs::path dir = fs::temp_directory_path() / ("cfear-sbatch-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path planted = dir / "planted";
  const std::string injected =
      std::string(kGrid) + "output: \"out\\ntouch${IFS}" + planted.string() + ";#\"\n";
  const auto hostile = cfear::study::planStudy(parseStudyText(injected, (dir / "s.yaml").string()));
  const std::string error = errorOf([&] { cfear::study::slurmScript(hostile, "/b", {0}); });
  EXPECT_NE(error.find("may not hold a control character"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  EXPECT_NE(error.find("out\\ntouch"), std::string::npos) << error;

  // Shell syntax in the study file's own path and the binary's: quoted, so only arguments.
  const fs::path sub = dir / "it's $(touch planted) `touch planted`";
  fs::create_directories(sub);
  const auto plan = cfear::study::planStudy(parseStudyText(kGrid, (sub / "s;#.yaml").string()),
                                            (dir / "out").string());
  const fs::path binary = dir / "fake $(touch planted) study";
  {
    std::ofstream fake(binary);
    fake << "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"$(dirname "
            "\"$0\")/args\"\n";
  }
  fs::permissions(binary, fs::perms::owner_all);
  const fs::path script = dir / "study.sbatch";
  {
    std::ofstream out(script);
    out << cfear::study::slurmScript(plan, binary.string(), {0, 1});
  }
  const std::string command = "cd '" + dir.string() + "' && SLURM_ARRAY_TASK_ID=1 sh study.sbatch";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream args(dir / "args");
  std::vector<std::string> got;
  for (std::string line; std::getline(args, line);) got.push_back(line);
  const std::vector<std::string> expected = {
      "run",    (sub / "s;#.yaml").string(), "--out", (dir / "out").string(), "--task", "1",
      "--quiet"};
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(fs::exists(planted)) << "the script ran a command from a path";
  EXPECT_FALSE(fs::exists(sub / "planted"));
  fs::remove_all(dir);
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
  // Whole numbers in full: %.1g wrote 10 as "1e+01", which a job folder name cannot hold.
  const auto whole = parseStudyText(
      "study: w\nsequences:\n  - dataset: sim\n    take: sim:urban\ngrid:\n"
      "  max_keyframes: {from: 2, to: 10, step: 2}\n  k: {from: 100, to: 300, step: 100}\n",
      "/tmp/w.yaml");
  EXPECT_EQ(whole.grid[0].values, (std::vector<std::string>{"2", "4", "6", "8", "10"}));
  EXPECT_EQ(whole.grid[1].values, (std::vector<std::string>{"100", "200", "300"}));
  EXPECT_EQ(cfear::study::planStudy(whole).settings.size(), 15u);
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
  // A key given twice: yaml-cpp kept the first and said nothing.
  EXPECT_NE(error(head + "study: again\n").find("/tmp/bad.yaml:5: 'study' is given twice"),
            std::string::npos);
  EXPECT_NE(error(head + "grid:\n  k: [8]\n  k: [12]\n").find("'k' is given twice"),
            std::string::npos);
  // A list as a key gave yaml-cpp's "bad conversion" without the file's name.
  EXPECT_NE(error(head + "grid:\n  [k, z_min]: [1, 2]\n")
                .find("/tmp/bad.yaml:6: a key must be a single word"),
            std::string::npos);
  EXPECT_NE(error("? [a, b]\n: 1\n").find("/tmp/bad.yaml:1: a key must be a single word"),
            std::string::npos);
  // Each range is bounded (1000 values), their product too: three ranges of 1001 values
  // ran 55 s to 3.6 GB and std::bad_alloc.
  EXPECT_NE(error(head + "grid:\n  k: {from: 1, to: 1001, step: 1}\n"
                         "  z_min: {from: 0, to: 250, step: 0.25}\n")
                .find("/tmp/bad.yaml: the grid makes 1002001 settings, over the limit of 10000"),
            std::string::npos);
}

// The study file is read whole: one over 1 MiB is refused before it is parsed (a 100 MB file
// reached std::bad_alloc at 4.5 GB), as are a folder and a device.
TEST(StudyFile, ReadsOnlyASmallRegularFile) {
  const cfear::test::TempFolder dir("study_size");
  const fs::path big = dir.path / "big.yaml";
  {
    std::ofstream out(big);
    out << "study: big\n# " << std::string(2 << 20, 'x') << "\n";
  }
  EXPECT_NE(errorOf([&] { cfear::study::readStudyFile(big.string()); }).find("over the limit"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { cfear::study::readStudyFile(dir.path.string()); }).find("a folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { cfear::study::readStudyFile("/dev/zero"); }).find("a device"),
            std::string::npos);
  // A byte order mark is not part of the first key.
  const fs::path bom = dir.path / "bom.yaml";
  std::ofstream(bom) << "\xEF\xBB\xBFstudy: b\nsequences:\n  - dataset: sim\n    take: sim:urban\n";
  EXPECT_EQ(cfear::study::readStudyFile(bom.string()).name, "b");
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

TEST(StudyFile, FindsBagsInARootAsSequences) {
  if (!cfear::test::haveData("oxford_tiny")) GTEST_SKIP() << "../shared/data/oxford_tiny is absent";
  // A root of two ROS 2 bags of the real scans and a file that is none; each bag is a sequence
  // named by its stem, and a root that is one bag is that sequence.
  cfear::test::TempFolder root("study_bags");
  const auto scans = cfear::openScanSequence(cfear::test::dataPath("oxford_tiny"));
  for (const char* name : {"drive_a.db3", "drive_b.db3"})
    cfear::writeRos2Bag((root.path / name).string(), *scans);
  std::ofstream(root.path / "notes.txt") << "not a bag\n";
  const auto plan = [&](const std::string& at, const std::string& take) {
    return cfear::study::planStudy(
        parseStudyText("study: b\nsequences:\n  - dataset: bag\n    root: " + at + take + "\n",
                       (root.path / "b.yaml").string()));
  };
  const auto all = plan(root.str(), "").sequences;
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].label, "drive_a");
  EXPECT_EQ(all[1].label, "drive_b");
  EXPECT_EQ(plan(root.str(), "\n    take: drive_b").sequences.size(), 1u);
  const auto one = plan((root.path / "drive_a.db3").string(), "").sequences;
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].label, "drive_a");
  EXPECT_NE(errorOf([&] { plan(root.str(), "\n    take: drive_c"); }).find("matches no bag"),
            std::string::npos);
}
