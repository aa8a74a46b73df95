// cfear_diagnose end to end on the realistic motorway: its table row says what the simulator
// knows (returns on traffic, gross pairs, what the confidence caught), the scene edits act
// (no traffic: no return on traffic; without the trees and vegetation beyond the barriers the
// motion is lost, which is what carries it), the figure is drawn, and bad flags are one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "test_data.h"

namespace {

using Result = cfear::test::ToolResult;
Result diagnose(const std::string& args) {
  return cfear::test::runTool("cfear_diagnose", args + " --quiet");
}

// The numbers of the row's cells, in order.
std::vector<double> numbers(const std::string& row) {
  std::vector<double> v;
  const std::regex number(R"((\d+(\.\d+)?))");
  for (auto it = std::sregex_iterator(row.begin(), row.end(), number); it != std::sregex_iterator();
       ++it)
    v.push_back(std::stod((*it)[1]));
  return v;
}

TEST(DiagnoseTool, TellsWhatCarriesTheMotionOnTheMotorway) {
  // | motorway 600 m seed 9, cfear-ctf-s10 | D % / R | gross | fallbacks | weak / slid |
  //   low of scans (caught of gross) | traffic % | matches % | ratio |
  // Cells: 2000 (m), 9 (seed), 10 (of ctf-s10), drift % and deg/100 m, gross pairs from scan
  // 20, fallbacks, weak and slid scans, low-confidence scans of all, gross pairs caught of all,
  // returns and matches on traffic (%), path length estimated / true.
  const Result as_is = diagnose("--simulate motorway --length-m 2000 --seed 9");
  ASSERT_EQ(as_is.code, 0) << as_is.err;
  std::vector<double> v = numbers(as_is.out);
  ASSERT_EQ(v.size(), 16u) << as_is.out;
  EXPECT_LT(v[3], 1.5) << as_is.out;           // measured 0.69 %
  EXPECT_EQ(v[5], 0) << as_is.out;             // no gross pair
  EXPECT_GT(v[13], 5.0) << as_is.out;          // returns on traffic: 12.3 %
  EXPECT_LT(v[14], 2.0) << as_is.out;          // matched as static: 0.9 %
  EXPECT_NEAR(v[15], 1.0, 0.01) << as_is.out;  // path length estimated / true: 0.998

  const Result quiet_road = diagnose("--simulate motorway --length-m 600 --seed 9 --no-traffic");
  ASSERT_EQ(quiet_road.code, 0) << quiet_road.err;
  v = numbers(quiet_road.out);
  ASSERT_EQ(v.size(), 16u) << quiet_road.out;
  EXPECT_EQ(v[13], 0.0) << quiet_road.out;
  EXPECT_EQ(v[14], 0.0) << quiet_road.out;

  // On this drive the trees and the vegetation beyond the barriers are what the points place
  // the scans by (on a shorter drive of the same seed, another world, they are not needed).
  const Result bare =
      diagnose("--simulate motorway --length-m 2000 --seed 9 --without tree_trunk,vegetation");
  ASSERT_EQ(bare.code, 0) << bare.err;
  v = numbers(bare.out);
  ASSERT_EQ(v.size(), 16u) << bare.out;
  EXPECT_GT(v[5], 20) << bare.out;            // gross pairs: the motion is lost
  EXPECT_GE(v[11], 0.9 * v[12]) << bare.out;  // and the confidence caught them
}

TEST(DiagnoseTool, DrawsTheMatchesOfChosenScans) {
  cfear::test::TempFolder dir("diagnose");
  const Result r = diagnose("--simulate motorway --length-m 200 --seed 9 --figures 5,20 --out " +
                            dir.path.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"match_scan_5.png", "match_scan_20.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path / f)) << f;
    EXPECT_GT(std::filesystem::file_size(dir.path / f), 10000u) << f;
  }
}

TEST(DiagnoseTool, BadFlagsAreOneLine) {
  const Result no_scene = diagnose("");
  EXPECT_EQ(no_scene.code, 1);
  EXPECT_EQ(no_scene.err, "cfear_diagnose: error: --simulate SCENE is required\n");
  const Result material = diagnose("--simulate motorway --without lamp");
  EXPECT_EQ(material.code, 1);
  EXPECT_NE(material.err.find("unknown material 'lamp'"), std::string::npos) << material.err;
  const Result figures = diagnose("--simulate motorway --figures 3,x");
  EXPECT_EQ(figures.code, 1);
  EXPECT_NE(figures.err.find("--figures: 'x' is not a scan index"), std::string::npos)
      << figures.err;
  const Result skip = diagnose("--simulate motorway --skip-s -1");
  EXPECT_EQ(skip.code, 1);
}

}  // namespace
