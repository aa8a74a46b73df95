// cfear_simulate end to end: its output is a dataset the other tools read, and bad
// parameters are one clear error line with a non-zero exit and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfear/datasets/scan_sequence.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;
Result simulate(const std::string& args) {
  return cfear::test::runTool("cfear_simulate", args + " --quiet");
}

TEST(SimulateTool, WritesAReadableDatasetInEachLayout) {
  cfear::test::TempFolder dir("simtool");
  for (const std::string format : {"oxford", "boreas", "mulran"}) {
    const fs::path out = dir.path / format;
    ASSERT_EQ(simulate("--scene highway --length-m 100 --seed 2 --max-scans 4 --format " + format +
                       " " + out.string())
                  .code,
              0);
    const auto seq = cfear::openScanSequence(out.string());
    EXPECT_EQ(cfear::datasetKindName(seq->kind()), format);
    EXPECT_EQ(seq->size(), 4u);
    EXPECT_TRUE(seq->groundTruth().has_value());
  }
}

TEST(SimulateTool, BadParametersAreOneLineErrors) {
  cfear::test::TempFolder dir("simbad");
  const fs::path out = dir.path / "out";
  const std::pair<std::string, std::string> cases[] = {
      {"--scene moon", "unknown scene 'moon'"},
      {"--sensor velodyne", "unknown sensor 'velodyne'"},
      {"--sensor mulran --format oxford",
       "sensor 'mulran' is recorded in the mulran layout, not oxford"},
      {"--length-m -5", "--length-m must be positive"},
      {"--length-m abc", "option '--length-m' needs a number"},
      {"--trajectory " + (dir.path / "missing.csv").string(), "missing.csv: cannot open"},
      {"--bogus", "unknown option '--bogus'"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = simulate(args + " " + out.string());
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.err.rfind("cfear_simulate: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  // An output folder with files in it is refused without --force.
  fs::create_directories(out);
  std::ofstream(out / "keep") << "x";
  const Result r = simulate("--max-scans 2 " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("output folder is not empty (use --force to overwrite)"), std::string::npos);
  EXPECT_EQ(simulate("--max-scans 2 --force " + out.string()).code, 0);
  EXPECT_TRUE(fs::exists(out / "keep"));
  EXPECT_TRUE(fs::exists(out / "radar.timestamps"));
}

}  // namespace
