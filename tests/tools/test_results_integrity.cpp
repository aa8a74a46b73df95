// Results as a unit: a results folder is complete or not there, also when the disk fills up,
// when a run is interrupted or killed, or when a rerun overwrites it; what a run records
// (config.txt) runs again to the same bits. The disk is filled for the tools by a file-size
// limit (setrlimit RLIMIT_FSIZE, inherited by the tool; SIGXFSZ ignored, so a write past it
// fails with EFBIG as a write on a full disk fails with ENOSPC).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using cfear::test::runTool;
using cfear::test::TempFolder;

struct FileSizeLimit {
  rlimit saved{};
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit limit = saved;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Nothing of `out` is left: neither the folder nor a staging folder beside it.
void expectNothingLeft(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out)) << out;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial"),
              std::string::npos)
        << e.path();
}

void expectOneErrorLine(const cfear::test::ToolResult& r, const std::string& tool,
                        const std::string& what) {
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.err.rfind(tool + ": error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(ResultsIntegrity, DiskFullDuringARunLeavesNoResultsFolder) {
  TempFolder dir("full_odo");
  const fs::path out = dir.path / "res";
  cfear::test::ToolResult r;
  {
    FileSizeLimit limit(64 * 1024);  // the keyframe map of 300 m passes 64 KiB early on
    r = runTool("cfear_odometry", "--simulate urban --length-m 300 --quiet --out " + out.string());
  }
  expectOneErrorLine(r, "cfear_odometry", "keyframe_map.pcd: write failed (disk full?)");
  expectNothingLeft(out);
}

// The same on a really full file system: a 12 KiB tmpfs (needs root to mount; skipped if not).
TEST(ResultsIntegrity, FullTmpfsLeavesNoResultsFolder) {
  TempFolder dir("tmpfs");
  const fs::path mnt = dir.path / "mnt";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=12k tmpfs " + mnt.string() + " 2>/dev/null").c_str()))
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): skipping";
  const auto r = runTool("cfear_odometry",
                         "--simulate urban --length-m 300 --quiet --out " + (mnt / "res").string());
  const auto r2 = runTool("cfear_convert", "--simulate urban " + (mnt / "pcd").string() +
                                               " --ascii --length-m 50 --quiet");
  // Binary: PCL's writer printed its own line and threw an exception without the file name.
  const auto r3 = runTool("cfear_convert",
                          "--simulate urban " + (mnt / "bin").string() + " --length-m 50 --quiet");
  const bool left = fs::exists(mnt / "res") || fs::exists(mnt / "pcd") || !fs::is_empty(mnt);
  std::system(("umount " + mnt.string()).c_str());
  expectOneErrorLine(r, "cfear_odometry", ": write failed (disk full?)");
  expectOneErrorLine(r2, "cfear_convert", "disk full?");
  expectOneErrorLine(r3, "cfear_convert", ".pcd: cannot write PCD file (disk full?)");
  EXPECT_FALSE(left) << "something was left on the full file system";
}

TEST(ResultsIntegrity, DiskFullDuringAsciiPcdConversionIsAnError) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  TempFolder dir("full_pcd");
  const fs::path out = dir.path / "pcd";
  cfear::test::ToolResult r;
  {
    // An ASCII PCD of an Oxford scan is about 150 KB: PCL's writer reports success when it is
    // cut at 100 KiB; the written file is checked instead.
    FileSizeLimit limit(100 * 1024);
    r = runTool("cfear_convert", cfear::test::dataPath("oxford_tiny") + " " + out.string() +
                                     " --ascii --no-gt --quiet");
  }
  expectOneErrorLine(r, "cfear_convert", ".pcd: PCD file incomplete (disk full?)");
  expectNothingLeft(out);
}

TEST(ResultsIntegrity, LateFailureLeavesThePreviousResultsAsTheyWere) {
  TempFolder dir("late");
  const fs::path out = dir.path / "res";
  const std::string args = "--simulate urban --length-m 300 --quiet --out " + out.string();
  ASSERT_EQ(runTool("cfear_odometry", args).code, 0);
  std::map<std::string, std::string> before;
  std::uintmax_t largest_other = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    before[f.path().filename().string()] = slurp(f.path());
    if (f.path().filename() != "keyframe_map.pcd")
      largest_other = std::max(largest_other, fs::file_size(f.path()));
  }
  ASSERT_GT(fs::file_size(out / "keyframe_map.pcd"), largest_other + 4096);
  cfear::test::ToolResult r;
  {  // every file fits but the keyframe map, the last one finished
    FileSizeLimit limit(largest_other + 2048);
    r = runTool("cfear_odometry", args + " --force --set z_min=61");
  }
  expectOneErrorLine(r, "cfear_odometry", "keyframe_map.pcd: write failed (disk full?)");
  std::map<std::string, std::string> after;
  for (const auto& f : fs::directory_iterator(out))
    after[f.path().filename().string()] = slurp(f.path());
  EXPECT_TRUE(before == after) << "the earlier results changed";
}

TEST(ResultsIntegrity, InterruptedRunKeepsEveryPoseAndSaysSo) {
  TempFolder dir("interrupt");
  const fs::path out = dir.path / "res";
  const std::string log = (dir.path / "log").string();
  // Started in the background, interrupted once the first rows are in the staged scans.csv.
  const std::string cmd = std::string(CFEAR_TOOLS_DIR) +
                          "/cfear_odometry --simulate urban --length-m 2000 --quiet --out " +
                          out.string() + " > " + log + " 2>&1 & echo $! > " + log + ".pid";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const pid_t pid = std::stoi(slurp(log + ".pid"));
  ASSERT_GT(pid, 1) << "never signal pid 0 or -1: that is the whole process group, ctest included";
  fs::path staged;
  for (int i = 0; i < 600 && staged.empty(); ++i) {
    for (const auto& e : fs::directory_iterator(dir.path))
      if (e.path().filename().string().rfind("res.partial.", 0) == 0 &&
          fs::exists(e.path() / "scans.csv") && fs::file_size(e.path() / "scans.csv") > 2000)
        staged = e.path();
    usleep(50000);
  }
  if (staged.empty()) ::kill(pid, SIGKILL);  // the run this test started, not left behind
  ASSERT_FALSE(staged.empty()) << "no staged scans.csv appeared";
  ::kill(pid, SIGINT);
  for (int i = 0; i < 600 && ::kill(pid, 0) == 0; ++i) usleep(50000);
  const std::string printed = slurp(log);
  EXPECT_NE(printed.find("(interrupted)"), std::string::npos) << printed;
  EXPECT_NE(printed.find("interrupted: the results hold the"), std::string::npos) << printed;
  EXPECT_EQ(slurp(out / "status.txt").rfind("status interrupted\nscans ", 0), 0u);
  std::ifstream csv(out / "scans.csv"), kitti(out / "trajectory_kitti.txt");
  std::size_t rows = 0, poses = 0;
  for (std::string l; std::getline(csv, l);) ++rows;
  for (std::string l; std::getline(kitti, l);) ++poses;
  EXPECT_GT(poses, 10u);
  EXPECT_EQ(rows, poses + 1);  // the header
  EXPECT_FALSE(fs::exists(staged));
}

TEST(ResultsIntegrity, FolderOfAKilledRunIsNamedByTheNext) {
  TempFolder dir("killed");
  const fs::path out = dir.path / "res";
  // What SIGKILL leaves: a staging folder whose process is gone (pid 2^22 - 1 is above
  // Linux's default pid_max of 2^22, so no process has it).
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const fs::path left = dir.path / ("res.partial." + std::string(host) + ".4194303");
  fs::create_directories(left);
  std::ofstream(left / "scans.csv") << "timestamp_us\n";
  const auto r =
      runTool("cfear_odometry", "--simulate urban --length-m 100 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cfear_odometry: note: " + left.string() +
                       " was left by a run that did not finish (process 4194303"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(left / "scans.csv"));  // the user's to read or remove
  EXPECT_TRUE(fs::exists(out / "status.txt"));
  EXPECT_EQ(slurp(out / "status.txt").rfind("status complete\n", 0), 0u);
}

TEST(ResultsIntegrity, RecordedConfigurationRerunsToTheSameBits) {
  TempFolder dir("rerun");
  const fs::path a = dir.path / "a", b = dir.path / "b";
  // Values that 6 significant digits would round, and a preset other than the default.
  ASSERT_EQ(runTool("cfear_odometry",
                    "--simulate urban --length-m 300 --quiet --preset cfear-3-p2d --set "
                    "loss_scale=0.123456789012345,z_min=61.000000001 --out " +
                        a.string())
                .code,
            0);
  const auto r =
      runTool("cfear_odometry", "--simulate urban --length-m 300 --quiet --config " +
                                    (a / "config.txt").string() + " --out " + b.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(a / "config.txt"), slurp(b / "config.txt"));
  EXPECT_NE(slurp(a / "config.txt").find("loss_scale = 0.123456789012345\n"), std::string::npos);
  EXPECT_EQ(slurp(a / "trajectory_kitti.txt"), slurp(b / "trajectory_kitti.txt"));
}

TEST(ResultsIntegrity, DatasetPathEndingInSlashOrDotKeepsTheSequenceName) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  TempFolder dir("slash");
  for (const std::string tail : {"/", "/.", "/./"}) {
    const fs::path out = dir.path / ("r" + std::to_string(tail.size()));
    const auto r = runTool("cfear_odometry", cfear::test::dataPath("oxford_tiny") + tail +
                                                 " --max-scans 3 --quiet --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "oxford_tiny.txt")) << tail;
    EXPECT_NE(r.out.find("cfear_odometry: oxford_tiny,"), std::string::npos) << r.out;
  }
}

TEST(ResultsIntegrity, EvalRefusesPosesItCannotStandBehind) {
  TempFolder dir("evalbad");
  const fs::path gt = dir.path / "gt.txt", est = dir.path / "est.txt";
  {
    std::ofstream g(gt), e(est);
    for (int i = 0; i < 200; ++i) {
      g << i * 250000 << " 1 0 0 " << i << " 0 1 0 0 0 0 1 0\n";
      if (i == 120)
        e << i * 250000 << " 0 0 0 0 0 0 0 0 0 0 0 0\n";  // once gave "drift 0.0000 %" and NaN
      else
        e << i * 250000 << " 1 0 0 " << i << " 0 1 0 0 0 0 1 0\n";
    }
  }
  const auto r =
      runTool("cfear_eval", "--gt " + gt.string() + " --est " + est.string() + " --format boreas");
  expectOneErrorLine(r, "cfear_eval", est.string() + ":121: the rotation is not orthonormal");
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}

}  // namespace
