// Bad input, each case with the one-line error it must produce: the readers throw
// cfear::Error naming the file and the problem, and cfear_convert turns that into one line
// on stderr, a non-zero exit and no output folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cfear/datasets/scan_files.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::dataPath;

namespace {

struct RunResult {
  int exit_code;
  std::string stderr_text;
};

RunResult runConvert(const std::string& arguments) {
  const auto r = cfear::test::runTool("cfear_convert", arguments + " --quiet");
  return {r.code, r.err};
}

// A writable copy of oxford_tiny to damage (in a temp folder, never in the repository).
struct OxfordCopy {
  cfear::test::TempFolder dir{"oxford"};
  OxfordCopy() { fs::copy(dataPath("oxford_tiny"), dir.path, fs::copy_options::recursive); }
  fs::path scan(int i) const {
    std::vector<fs::path> pngs;
    for (const auto& e : fs::directory_iterator(dir.path / "radar")) pngs.push_back(e.path());
    std::sort(pngs.begin(), pngs.end());
    return pngs.at(i);
  }
};

void expectError(const std::function<void()>& f, const std::string& where,
                 const std::string& what) {
  try {
    f();
    FAIL() << "no error; expected '" << what << "'";
  } catch (const cfear::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

void expectConvertFails(const std::string& args, const std::string& what, const fs::path& out) {
  const RunResult r = runConvert(args);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.stderr_text.rfind("cfear_convert: error: ", 0), 0u) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(what), std::string::npos) << r.stderr_text;
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  if (!out.empty()) {
    EXPECT_FALSE(fs::exists(out)) << "partial output left at " << out;
    for (const auto& e : fs::directory_iterator(out.parent_path()))
      EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial"),
                std::string::npos);
  }
}

class BadOxford : public ::testing::Test {
 protected:
  void SetUp() override { CFEAR_REQUIRE_DATA("oxford_tiny"); }
};

TEST_F(BadOxford, TruncatedPng) {
  OxfordCopy copy;
  const fs::path victim = copy.scan(4);
  fs::resize_file(victim, fs::file_size(victim) / 2);
  const auto seq = cfear::openScanSequence(copy.dir.str());
  expectError([&] { seq->read(4); }, victim.string(), "not a readable PNG image (truncated");
  const fs::path out = copy.dir.path / "out";
  expectConvertFails(copy.dir.str() + " " + out.string(), "not a readable PNG image", out);
}

TEST_F(BadOxford, CorruptPng) {
  OxfordCopy copy;
  const fs::path victim = copy.scan(2);
  {  // one flipped byte in the middle of the image data
    std::fstream f(copy.scan(1), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(copy.scan(1)) / 2));
    f.put('\x5a');
  }
  expectError([&] { cfear::decodeOxfordScan(copy.scan(1).string()); }, copy.scan(1).string(),
              "corrupt: CRC mismatch in chunk IDAT");
  std::ofstream(victim, std::ios::binary) << "this is not a png at all";
  expectError([&] { cfear::decodeOxfordScan(victim.string()); }, victim.string(),
              "not a readable PNG image (no PNG signature)");
}

TEST_F(BadOxford, PngOfTheWrongWidth) {
  CFEAR_REQUIRE_DATA("boreas_rt_frame/test_frame.png");
  // A Boreas RAS6 frame is 6859 pixels wide: not an Oxford scan.
  expectError([&] { cfear::decodeOxfordScan(dataPath("boreas_rt_frame/test_frame.png")); },
              "test_frame.png", "6848 range bins); expected 3768 bins");
  expectError([&] { cfear::decodeBoreasScan(dataPath("oxford_tiny/radar/1547131046353776.png")); },
              "1547131046353776.png", "expected 3360 or 6848 bins");
}

TEST_F(BadOxford, NonMonotonicAndDuplicateTimestamps) {
  OxfordCopy copy;
  const fs::path list = copy.dir.path / "radar.timestamps";
  std::vector<std::string> lines;
  {
    std::ifstream in(list);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  auto write = [&](const std::vector<std::string>& l) {
    std::ofstream out(list);
    for (const auto& x : l) out << x << '\n';
  };
  auto swapped = lines;
  std::swap(swapped[3], swapped[4]);
  write(swapped);
  expectError([&] { cfear::openScanSequence(copy.dir.str()); }, "radar.timestamps:5",
              "non-monotonic timestamp");
  auto duplicated = lines;
  duplicated[5] = duplicated[4];
  write(duplicated);
  expectError([&] { cfear::openScanSequence(copy.dir.str()); }, "radar.timestamps:6",
              "duplicate timestamp");
  const fs::path out = copy.dir.path / "out";
  expectConvertFails(copy.dir.str() + " " + out.string(), "duplicate timestamp", out);
}

TEST_F(BadOxford, GroundTruthRowsMissing) {
  OxfordCopy copy;
  const fs::path csv = copy.dir.path / "gt" / "radar_odometry.csv";
  std::vector<std::string> kept;
  {
    std::ifstream in(csv);
    for (std::string l; std::getline(in, l);)
      if (l.find(",1547131047604949,") == std::string::npos) kept.push_back(l);  // scan 5's row
  }
  {
    std::ofstream out(csv);
    for (const auto& l : kept) out << l << '\n';
  }
  expectError([&] { cfear::openScanSequence(copy.dir.str()); }, "radar_odometry.csv",
              "no ground-truth row from scan 1547131047356527 to scan 1547131047604949");
  // Conversion without ground truth still works when asked for explicitly.
  const fs::path out = copy.dir.path / "out";
  EXPECT_EQ(runConvert(copy.dir.str() + " " + out.string() + " --no-gt").exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "ground_truth.tum"));
}

TEST_F(BadOxford, MissingScanFile) {
  OxfordCopy copy;
  fs::remove(copy.scan(7));
  expectError([&] { cfear::openScanSequence(copy.dir.str()); }, "radar.timestamps:8", "is missing");
}

TEST(BadFolders, EmptyMissingAndUnreadable) {
  cfear::test::TempFolder dir("bad");
  const fs::path out = dir.path / "out";
  expectConvertFails(dir.str() + " " + out.string(), "not a radar dataset folder", out);
  expectConvertFails((dir.path / "nope").string() + " " + out.string(), "does not exist", out);
  // A Boreas-like folder whose radar/ cannot be listed. Root can read anything, so make
  // radar a file instead of a folder to get the same failure for every user.
  fs::create_directories(dir.path / "applanix");
  std::ofstream(dir.path / "radar") << "x";
  expectConvertFails(dir.str() + " " + out.string(), "not a radar dataset folder", out);
}

TEST(BadFlags, UnknownFlagAndBadValues) {
  cfear::test::TempFolder dir("flags");
  const std::string out = (dir.path / "out").string();
  expectConvertFails("--frobnicate a b", "unknown option '--frobnicate'", {});
  expectConvertFails("a b --k twelve", "--k: k needs a whole number, got 'twelve'", {});
  expectConvertFails("a b --z-min 300", "--z-min: z_min must be >= 0 and <= 255 (got 300)", {});
  // once printed std::bad_alloc
  expectConvertFails("a b --k 1000000000", "--k: k must be >= 1 and <= 4096 (got 1000000000)", {});
  expectConvertFails("onlyone", "expected a dataset folder and an output folder", {});
  expectConvertFails("a b --dataset kitti", "unknown dataset 'kitti'", {});
}

TEST_F(BadOxford, RefusesToOverwriteWithoutForce) {
  OxfordCopy copy;
  const fs::path out = copy.dir.path / "out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  const RunResult r = runConvert(copy.dir.str() + " " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("output folder is not empty (use --force to overwrite)"),
            std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  EXPECT_EQ(runConvert(copy.dir.str() + " " + out.string() + " --force").exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "1547131046353776.pcd"));
}

}  // namespace
