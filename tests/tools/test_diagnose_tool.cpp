// cfear_diagnose end to end on the realistic motorway: its table row says what the simulator
// knows (returns on traffic, gross pairs, what the confidence caught), the scene edits and
// settings act (docs/motorway.md, "What loses the motion": CFEAR alone loses the motion with
// or without traffic; the slide keeps it on the azimuth peaks, not on the k-strongest points),
// the figure is drawn, and bad flags are one line.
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

  // CFEAR alone (no slide) loses it, with the traffic gone as well: the traffic is not why.
  const Result alone = diagnose(
      "--simulate motorway --length-m 800 --seed 9 --no-traffic --set slide_along_points=0");
  ASSERT_EQ(alone.code, 0) << alone.err;
  v = numbers(alone.out);
  ASSERT_EQ(v.size(), 17u) << alone.out;  // one more: the 0 of slide_along_points=0
  EXPECT_GT(v[4], 50.0) << alone.out;     // drift %: the motion is lost
  EXPECT_EQ(v[14], 0.0) << alone.out;     // no return on traffic
  EXPECT_EQ(v[15], 0.0) << alone.out;

  // Sliding on the k-strongest points instead of the azimuth peaks: the barriers take the
  // strongest bins of nearly every azimuth and the points no longer place the scans.
  const Result bins =
      diagnose("--simulate motorway --length-m 2000 --seed 9 --set slide_peaks_per_azimuth=0");
  ASSERT_EQ(bins.code, 0) << bins.err;
  v = numbers(bins.out);
  ASSERT_EQ(v.size(), 17u) << bins.out;
  EXPECT_GT(v[4], 5.0) << bins.out;  // measured 13.7 %
  EXPECT_GT(v[6], 20) << bins.out;   // gross pairs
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
