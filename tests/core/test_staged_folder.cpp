// Staged results folders: complete or absent, never two runs mixed, and the folder of a run
// that did not finish found by the next (pid, host) or refused while that run still goes on.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

#include "cfear/error.h"
#include "cfear/io/staged_folder.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using cfear::test::errorOf;

std::string hostName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace

TEST(StagedFolder, AppearsOnlyOnCommitWithItsManifest) {
  cfear::test::TempFolder dir("staged");
  const fs::path out = dir.path / "res";
  {
    cfear::StagedFolder staged(out.string(), false);
    const fs::path stage = staged.begin();
    EXPECT_EQ(stage.filename().string(),
              "res.partial." + hostName() + "." + std::to_string(::getpid()));
    std::ofstream(stage / "a.txt") << "a";
    EXPECT_FALSE(fs::exists(out));
  }  // destroyed without commit: nothing is left
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir.path));
  cfear::StagedFolder staged(out.string(), false);
  std::ofstream(staged.begin() / "a.txt") << "a";
  staged.commit();
  std::ifstream manifest(out / cfear::StagedFolder::kManifest);
  std::string line;
  std::getline(manifest, line);
  EXPECT_EQ(line, "a.txt");
}

TEST(StagedFolder, OverwritingRemovesTheEarlierRunsFilesButNotTheUsers) {
  cfear::test::TempFolder dir("overwrite");
  const fs::path out = dir.path / "res";
  {
    cfear::StagedFolder first(out.string(), false);
    std::ofstream(first.begin() / "trajectory.txt") << "1";
    std::ofstream(first.stage() / "drift.txt") << "0.5 %";
    first.commit();
  }
  std::ofstream(out / "my_notes.md") << "mine";
  EXPECT_NE(errorOf([&] {
              cfear::StagedFolder again(out.string(), false);
            }).find("output folder is not empty (use --force to overwrite)"),
            std::string::npos);
  cfear::StagedFolder second(out.string(), true);  // a run without ground truth: no drift.txt
  std::ofstream(second.begin() / "trajectory.txt") << "2";
  second.commit();
  EXPECT_FALSE(fs::exists(out / "drift.txt")) << "a stale drift.txt beside a new trajectory";
  EXPECT_TRUE(fs::exists(out / "my_notes.md"));
  std::ifstream t(out / "trajectory.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(t), {}), "2");
}

TEST(StagedFolder, NamesAKilledRunsFolderAndRefusesARunningOnes) {
  cfear::test::TempFolder dir("leftover");
  const fs::path out = dir.path / "res";
  const fs::path dead = dir.path / ("res.partial." + hostName() + ".4194303");
  fs::create_directories(dead);
  {
    cfear::StagedFolder staged(out.string(), false);
    ASSERT_EQ(staged.leftovers().size(), 1u);
    EXPECT_EQ(staged.leftovers()[0],
              dead.string() + " was left by a run that did not finish (process 4194303 on " +
                  hostName() + "); its files are kept there for you to read or remove");
  }
  fs::remove_all(dead);
  // Made on another host sharing the file system: that process cannot be asked from here.
  const fs::path elsewhere = dir.path / "res.partial.node17.4242";
  fs::create_directories(elsewhere);
  {
    cfear::StagedFolder staged(out.string(), false);
    ASSERT_EQ(staged.leftovers().size(), 1u);
    EXPECT_EQ(staged.leftovers()[0], elsewhere.string() +
                                         " belongs to process 4242 on host node17, which may "
                                         "still be running; it is left as it is");
  }
  fs::remove_all(elsewhere);
  // This process is alive on this host: a second writer of the same results.
  const fs::path live =
      dir.path / ("res.partial." + hostName() + "." + std::to_string(::getppid()));
  fs::create_directories(live);
  EXPECT_EQ(errorOf([&] { cfear::StagedFolder staged(out.string(), false); }),
            out.string() + ": another run (process " + std::to_string(::getppid()) +
                ") is writing this folder; its files are in " + live.string());
}

// A stage named by a pid that a later, unrelated process now has (pids are reused): that
// process started after the stage was last written to, so it is not the writer, and the
// folder must not be blocked for ever.
TEST(StagedFolder, APidReusedByALaterProcessDoesNotBlockTheFolder) {
  cfear::test::TempFolder dir("reused");
  const fs::path out = dir.path / "res";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execlp("sleep", "sleep", "30", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_GT(child, 1);
  const fs::path stage = dir.path / ("res.partial." + hostName() + "." + std::to_string(child));
  fs::create_directories(stage);
  fs::last_write_time(stage, fs::last_write_time(stage) - std::chrono::hours(1));
  std::string error = "no error";
  std::size_t dead = 0;
  try {
    cfear::StagedFolder staged(out.string(), false);
    dead = staged.deadStages().size();
  } catch (const cfear::Error& e) {
    error = e.what();
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(error, "no error");
  EXPECT_EQ(dead, 1u);
}

// A folder where the run writes a file (out/trajectory_kitti.txt made by hand): the moves
// would stop halfway, leaving the new scans.csv beside the old results. Refused before the
// first move.
TEST(StagedFolder, AConflictingEntryMovesNothing) {
  cfear::test::TempFolder dir("conflict");
  const fs::path out = dir.path / "res";
  fs::create_directories(out / "trajectory_kitti.txt");
  std::ofstream(out / "notes.txt") << "mine\n";
  std::string error = "no error";
  try {
    cfear::StagedFolder staged(out.string(), true);
    const fs::path stage = staged.begin();
    std::ofstream(stage / "scans.csv") << "t\n";
    std::ofstream(stage / "trajectory_kitti.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n";
    staged.commit();
  } catch (const cfear::Error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, (out / "trajectory_kitti.txt").string() +
                       ": is a folder where the run writes a file; nothing was moved");
  EXPECT_FALSE(fs::exists(out / "scans.csv"));
  EXPECT_TRUE(fs::is_directory(out / "trajectory_kitti.txt"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
}

TEST(StagedFolder, DestinationEndingInSlashIsTheFolderItself) {
  cfear::test::TempFolder dir("slashout");
  cfear::StagedFolder staged((dir.path / "res").string() + "/", false);
  EXPECT_EQ(staged.destination().filename(), "res");
}
