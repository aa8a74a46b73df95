// Trajectory files (KITTI, TUM, Boreas) and the pose helpers they rely on. Evaluation
// compares files written by one run with files written by another tool, so round trips must
// not lose a bit, and a malformed file must fail loudly with the file and line.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cfear/error.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pose.h"

namespace fs = std::filesystem;
using cfear::TrajectoryFormat;

namespace {

// One fresh folder per test (tests may run in parallel processes: pid + test name).
class TrajectoryIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("cfear_trajio_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  fs::path dir_;
};

// Non-trivial 3-D rotations (all three angles non-zero, some beyond +-pi/2), translations of
// kilometre scale with many significant digits, and UNIX-microsecond stamps (~1.5e15 us,
// more digits than a float holds and close to the limit of seconds-as-double).
cfear::Trajectory sampleTrajectory() {
  cfear::Trajectory t;
  for (int i = 0; i < 20; ++i) {
    cfear::StampedPose p;
    p.timestamp_us = 1547131046353776LL + 250123LL * i + (i % 3);
    p.pose = cfear::poseFromXyzRpy(1234.56789 * std::sin(0.3 * i) + 0.1, -987.654321 * i / 7.0,
                                   3.14159 * std::cos(i), 0.3 + 0.1 * i, -0.7 + 0.05 * i,
                                   -3.0 + 0.31 * i);
    t.push_back(p);
  }
  return t;
}

bool bitwiseEqual(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  for (int i = 0; i < 16; ++i)
    if (std::memcmp(&a.data()[i], &b.data()[i], sizeof(double)) != 0) return false;
  return true;
}

std::vector<std::string> readLines(const std::string& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// The exception must be cfear::Error and its message must contain `needle` (file:line).
void expectErrorContaining(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << needle;
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not contain '" << needle << "'";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

const std::string kIdentityRows = "1 0 0 0 0 1 0 0 0 0 1 0";

}  // namespace

TEST_F(TrajectoryIo, KittiRoundTripIsBitwiseExact) {
  const auto in = sampleTrajectory();
  cfear::writeTrajectory(path("k.txt"), in, TrajectoryFormat::kKitti);
  const auto out = cfear::readTrajectory(path("k.txt"), TrajectoryFormat::kKitti);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_TRUE(bitwiseEqual(out[i].pose, in[i].pose)) << "pose " << i;
    EXPECT_EQ(out[i].timestamp_us, 0) << "KITTI has no timestamps";
  }
}

TEST_F(TrajectoryIo, TumRoundTripKeepsStampsAndTranslationExactly) {
  const auto in = sampleTrajectory();
  cfear::writeTrajectory(path("t.tum"), in, TrajectoryFormat::kTum);
  const auto out = cfear::readTrajectory(path("t.tum"), TrajectoryFormat::kTum);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].timestamp_us, in[i].timestamp_us) << "pose " << i;
    for (int r = 0; r < 3; ++r) EXPECT_EQ(out[i].pose(r, 3), in[i].pose(r, 3)) << "pose " << i;
    // The rotation passes through a quaternion (the TUM format itself); exact to rounding.
    EXPECT_LT((out[i].pose.topLeftCorner<3, 3>() - in[i].pose.topLeftCorner<3, 3>())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15)
        << "pose " << i;
  }
}

// The file holds the inverse pose, so reading inverts a second time (a general 4x4 inverse,
// so that matrices whose rotations were rounded survive too): the pose comes back to
// rounding (a few ulps). What must hold exactly is the printed inverse (next test).
TEST_F(TrajectoryIo, BoreasRoundTripIsExactUpToTheDoubleInversion) {
  const auto in = sampleTrajectory();
  cfear::writeTrajectory(path("b.txt"), in, TrajectoryFormat::kBoreas);
  const auto out = cfear::readTrajectory(path("b.txt"), TrajectoryFormat::kBoreas);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].timestamp_us, in[i].timestamp_us) << "pose " << i;
    const Eigen::Matrix3d r_out = out[i].pose.topLeftCorner<3, 3>(),
                          r_in = in[i].pose.topLeftCorner<3, 3>();
    EXPECT_LE((r_out - r_in).cwiseAbs().maxCoeff(), 8 * std::numeric_limits<double>::epsilon())
        << "pose " << i;
    const Eigen::Vector3d t_out = out[i].pose.topRightCorner<3, 1>(),
                          t_in = in[i].pose.topRightCorner<3, 1>();
    EXPECT_LE((t_out - t_in).cwiseAbs().maxCoeff(),
              8 * std::numeric_limits<double>::epsilon() * t_in.norm())
        << "pose " << i;
    EXPECT_EQ(out[i].pose.row(3), in[i].pose.row(3)) << "pose " << i;
  }
}

// A Boreas file with a rounded rotation near the reader's limit: R = 0.99502 x a rotation has
// R^T R - I = -0.00995 (accepted, the limit is 1e-2) while the inverse, which the pose holds, is
// 0.01005 off. The writer must check what it writes (the file's matrix, again the one read), not
// the pose: it refused this file once (a fuzz finding).
TEST_F(TrajectoryIo, BoreasFileNearTheRigidityLimitWritesBack) {
  const double s = std::sqrt(0.99005), c = std::cos(0.2) * s, n = std::sin(0.2) * s;
  {
    std::ofstream f(path("limit.txt"));
    f << "1606417103278861 " << c << ' ' << -n << " 0 1.5 " << n << ' ' << c << " 0 -2 0 0 " << s
      << " 0\n";
  }
  const auto in = cfear::readTrajectory(path("limit.txt"), TrajectoryFormat::kBoreas);
  ASSERT_EQ(in.size(), 1u);
  ASSERT_NO_THROW(cfear::writeTrajectory(path("limit_out.txt"), in, TrajectoryFormat::kBoreas));
  const auto out = cfear::readTrajectory(path("limit_out.txt"), TrajectoryFormat::kBoreas);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LE((out[0].pose - in[0].pose).cwiseAbs().maxCoeff(), 1e-12);
  // Written as KITTI the pose itself is the file's matrix, 0.01005 off: refused, as the reader
  // would refuse that file.
  EXPECT_THROW(cfear::writeTrajectory(path("limit.kitti"), in, TrajectoryFormat::kKitti),
               cfear::Error);
}

// pyboreas stores T_rk_r0 (world -> scan); the file must hold the inverse of our pose.
TEST_F(TrajectoryIo, BoreasFileHoldsTheInversePose) {
  const auto in = sampleTrajectory();
  cfear::writeTrajectory(path("b.txt"), in, TrajectoryFormat::kBoreas);
  const auto lines = readLines(path("b.txt"));
  ASSERT_EQ(lines.size(), in.size());
  for (std::size_t i : {std::size_t{0}, std::size_t{7}, in.size() - 1}) {
    std::istringstream tokens(lines[i]);
    std::string stamp;
    tokens >> stamp;
    EXPECT_EQ(stamp, std::to_string(in[i].timestamp_us));
    const Eigen::Matrix4d inv = in[i].pose.inverse();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        std::string token;
        ASSERT_TRUE(tokens >> token) << "line " << i;
        EXPECT_EQ(std::strtod(token.c_str(), nullptr), inv(r, c))
            << "line " << i << " entry " << r << c;
      }
    std::string extra;
    EXPECT_FALSE(tokens >> extra) << "13 fields expected";
  }
  // Reading gives back the pose to rounding (the printed numbers lose no digits).
  const auto out = cfear::readTrajectory(path("b.txt"), TrajectoryFormat::kBoreas);
  for (std::size_t i = 0; i < in.size(); ++i)
    EXPECT_LT((out[i].pose - in[i].pose).cwiseAbs().maxCoeff(),
              1e-12 * (1 + in[i].pose.cwiseAbs().maxCoeff()))
        << i;
}

// Seconds with exactly 6 decimals keep microseconds exact and are what evo expects.
TEST_F(TrajectoryIo, TumStampsAreSecondsWithSixDecimals) {
  cfear::Trajectory t(3);
  t[0].timestamp_us = 1547131046480034;
  t[1].timestamp_us = 1547131047000001;  // leading zeros in the fraction must stay
  t[2].timestamp_us = 1547131048000000;
  cfear::writeTrajectory(path("t.tum"), t, TrajectoryFormat::kTum);
  const auto lines = readLines(path("t.tum"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].substr(0, 18), "1547131046.480034 ");
  EXPECT_EQ(lines[1].substr(0, 18), "1547131047.000001 ");
  EXPECT_EQ(lines[2].substr(0, 18), "1547131048.000000 ");
  for (const auto& l : lines)
    EXPECT_TRUE(std::regex_search(l, std::regex("^[0-9]+\\.[0-9]{6} "))) << l;
}

TEST_F(TrajectoryIo, MalformedKittiNamesFileAndLine) {
  const std::string good = kIdentityRows + "\n";
  for (const std::string& bad :
       {std::string("1 0 0 0 0 1 0 0 0 0 1"), std::string("1 0 0 0 0 1 0 0 0 0 1 0 7"),
        std::string("1 0 0 x 0 1 0 0 0 0 1 0"), std::string("1 0 0 nan 0 1 0 0 0 0 1 0"),
        std::string("1 0 0 inf 0 1 0 0 0 0 1 0"), std::string("1 0 0 0 0 1 0 0 0 0 1 0abc")}) {
    const auto p = writeText("k.txt", good + good + bad + "\n" + good);
    expectErrorContaining([&] { cfear::readTrajectory(p, TrajectoryFormat::kKitti); }, p + ":3:");
  }
}

TEST_F(TrajectoryIo, MalformedTumNamesFileAndLine) {
  // A comment and a blank line first: line numbers must count physical lines.
  const std::string head = "# t x y z qx qy qz qw\n\n";
  for (const std::string& bad : {std::string("3.0 0 0 0 0 0 0"),         // 7 fields
                                 std::string("3.0 0 0 0 0 0 0 1 5"),     // 9 fields
                                 std::string("3.0 0 zero 0 0 0 0 1"),    // non-numeric
                                 std::string("3.0 0 0 NaN 0 0 0 1"),     // NaN
                                 std::string("3.0 0 0 0 0 0 0 -inf"),    // inf
                                 std::string("1.0 0 0 0 0 0 0 1"),       // stamp goes back
                                 std::string("2.0 0 0 0 0 0 0 1"),       // stamp repeats
                                 std::string("3.0 0 0 0 0 0 0 0.9")}) {  // non-unit quaternion
    const auto p = writeText("t.tum", head + "2.0 0 0 0 0 0 0 1\n" + bad + "\n");
    expectErrorContaining([&] { cfear::readTrajectory(p, TrajectoryFormat::kTum); }, p + ":4:");
  }
  const auto p = writeText("t.tum", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1\n3.0 0 0 0 0 0 2 0\n");
  expectErrorContaining([&] { cfear::readTrajectory(p, TrajectoryFormat::kTum); }, p + ":3:");
}

TEST_F(TrajectoryIo, MalformedBoreasNamesFileAndLine) {
  const std::string good1 = "1547131046353776 " + kIdentityRows + "\n";
  const std::string good2 = "1547131046606586 " + kIdentityRows + "\n";
  for (const std::string& bad : std::vector<std::string>{
           "1547131046858560 1 0 0 0 0 1 0 0 0 0 1",       // 12 fields
           "1547131046858560 1 0 0 0 0 1 0 0 0 0 1 0 0",   // 14 fields
           "1547131046858560 1 0 0 0 0 1 0 0 0 0 1 zero",  // non-numeric
           "1547131046858560 1 0 0 nan 0 1 0 0 0 0 1 0",   // NaN
           "1547131046858560 1 0 0 inf 0 1 0 0 0 0 1 0",   // inf
           "1547131046353776 " + kIdentityRows,            // stamp goes back
           "1547131046606586 " + kIdentityRows,            // stamp repeats
           "1547131046858560.5 " + kIdentityRows}) {       // stamp is not integer us
    const auto p = writeText("b.txt", good1 + good2 + bad + "\n");
    expectErrorContaining([&] { cfear::readTrajectory(p, TrajectoryFormat::kBoreas); }, p + ":3:");
  }
}

TEST_F(TrajectoryIo, MissingFileNamesTheFile) {
  const auto p = path("does_not_exist.txt");
  for (auto f : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum, TrajectoryFormat::kBoreas})
    expectErrorContaining([&] { cfear::readTrajectory(p, f); }, p);
}

TEST_F(TrajectoryIo, FormatNames) {
  for (auto f : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum, TrajectoryFormat::kBoreas})
    EXPECT_EQ(cfear::trajectoryFormatFromName(cfear::trajectoryFormatName(f)), f);
  EXPECT_EQ(cfear::trajectoryFileSuffix(TrajectoryFormat::kTum), ".tum");
  EXPECT_EQ(cfear::trajectoryFileSuffix(TrajectoryFormat::kKitti), ".txt");
  for (const char* bad : {"", "kitty", "euroc", "tum "})
    EXPECT_THROW(cfear::trajectoryFormatFromName(bad), cfear::Error) << "'" << bad << "'";
}

// A failed write must leave nothing behind (no partial result, no temporary file).
TEST_F(TrajectoryIo, WriteIntoMissingFolderThrowsAndLeavesNoFile) {
  const auto target = path("no_such_folder/out.txt");
  EXPECT_THROW(cfear::writeTrajectory(target, sampleTrajectory(), TrajectoryFormat::kKitti),
               cfear::Error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(path("no_such_folder")));
  EXPECT_TRUE(fs::is_empty(dir_)) << "something was left in " << dir_;
}

TEST_F(TrajectoryIo, SuccessfulWritesLeaveNoTemporaryFiles) {
  for (auto f : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum, TrajectoryFormat::kBoreas}) {
    const auto p = path("traj_" + cfear::trajectoryFormatName(f) + cfear::trajectoryFileSuffix(f));
    cfear::writeTrajectory(p, sampleTrajectory(), f);
    cfear::writeTrajectory(p, sampleTrajectory(), f);  // overwriting goes through rename too
    EXPECT_EQ(readLines(p).size(), sampleTrajectory().size());
  }
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_NE(e.path().filename().string().rfind(".tmp.", 0), 0u) << "leftover " << e.path();
  }
  EXPECT_EQ(files, 3);
}

// Reading what is not a trajectory file is an error naming it, never an empty trajectory: a
// folder, an endless device, a pipe, a file over the size limit (sparse: no disk used), a
// path with a NUL (it would be cut there). A UTF-8 byte order mark is skipped.
TEST_F(TrajectoryIo, ReadsOnlyRegularFilesAndSaysWhatElseItWasGiven) {
  expectErrorContaining([&] { cfear::readTrajectory(dir_.string(), TrajectoryFormat::kKitti); },
                        "a folder, not a file");
  expectErrorContaining([&] { cfear::readTrajectory("/dev/zero", TrajectoryFormat::kKitti); },
                        "/dev/zero: cannot read trajectory file: a device");
  expectErrorContaining([&] { cfear::detectTrajectoryFormat("/dev/zero"); }, "a device");
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  expectErrorContaining([&] { cfear::readTrajectory(path("pipe"), TrajectoryFormat::kKitti); },
                        "a pipe");
  { std::ofstream big(path("big.txt")); }
  fs::resize_file(path("big.txt"), (std::uintmax_t{1} << 30) + 1);
  expectErrorContaining([&] { cfear::readTrajectory(path("big.txt"), TrajectoryFormat::kKitti); },
                        "over the limit");
  const std::string good = writeText("good.txt", kIdentityRows + "\n");
  expectErrorContaining(
      [&] { cfear::readTrajectory(good + std::string("\0.x", 3), TrajectoryFormat::kKitti); },
      "may not hold a NUL");
  const std::string bom = writeText("bom.txt", "\xEF\xBB\xBF" + kIdentityRows + "\n");
  EXPECT_EQ(cfear::readTrajectory(bom, TrajectoryFormat::kKitti).size(), 1u);
  EXPECT_EQ(cfear::detectTrajectoryFormat(bom), TrajectoryFormat::kKitti);
  // A NUL inside a line shows in the message as \0 instead of ending it there.
  const std::string nul = writeText("nul.txt", kIdentityRows + std::string("\0x\n", 3));
  try {
    cfear::readTrajectory(nul, TrajectoryFormat::kKitti);
    ADD_FAILURE() << "a line with a NUL was read";
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find("\\0"), std::string::npos) << e.what();
  }
}

// An atomic write renames over its destination: a symbolic link would become a file (and
// its target left as it was), a device node or a pipe a regular file. Refused, and the link
// still points where it did; a NaN or infinite pose is not written either.
TEST_F(TrajectoryIo, WritesNeverReplaceALinkADeviceOrAPipe) {
  const cfear::Trajectory t = sampleTrajectory();
  const std::string target = writeText("target.txt", "kept\n");
  fs::create_symlink(target, path("link.txt"));
  expectErrorContaining(
      [&] { cfear::writeTrajectory(path("link.txt"), t, TrajectoryFormat::kKitti); },
      "is a symbolic link: not replaced");
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(readLines(target), std::vector<std::string>{"kept"});
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  expectErrorContaining([&] { cfear::writeTrajectory(path("pipe"), t, TrajectoryFormat::kKitti); },
                        "is a pipe");
  EXPECT_EQ(fs::status(path("pipe")).type(), fs::file_type::fifo);
  expectErrorContaining(
      [&] {
        cfear::writeTrajectory(path("t.txt") + std::string("\0x", 2), t, TrajectoryFormat::kKitti);
      },
      "may not hold a NUL");
  EXPECT_FALSE(fs::exists(path("t.txt")));
  cfear::Trajectory bad = t;
  bad[4].pose(0, 3) = std::numeric_limits<double>::infinity();
  expectErrorContaining(
      [&] { cfear::writeTrajectory(path("inf.tum"), bad, TrajectoryFormat::kTum); },
      "pose 4 holds a NaN or infinite entry");
  EXPECT_FALSE(fs::exists(path("inf.tum")));
}

// The reader refuses an empty file ("empty trajectory file"), so the writer refuses to make
// one: no file appears, and a file already there keeps its poses.
TEST_F(TrajectoryIo, WritingNoPosesIsAnErrorAndWritesNothing) {
  for (auto f : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum, TrajectoryFormat::kBoreas}) {
    const auto p = path("empty_" + cfear::trajectoryFormatName(f) + ".txt");
    try {
      cfear::writeTrajectory(p, cfear::Trajectory{}, f);
      ADD_FAILURE() << "an empty trajectory was written to " << p;
    } catch (const cfear::Error& e) {
      EXPECT_EQ(std::string(e.what()), p + ": no poses: not written");
      EXPECT_EQ(e.where(), p);
    }
    EXPECT_FALSE(fs::exists(p));
  }
  EXPECT_TRUE(fs::is_empty(dir_)) << "something was left in " << dir_;

  const auto kept = path("kept.txt");
  cfear::writeTrajectory(kept, sampleTrajectory(), TrajectoryFormat::kKitti);
  EXPECT_THROW(cfear::writeTrajectory(kept, {}, TrajectoryFormat::kKitti), cfear::Error);
  EXPECT_EQ(cfear::readTrajectory(kept, TrajectoryFormat::kKitti).size(),
            sampleTrajectory().size());
}
