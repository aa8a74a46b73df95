// The tools' progress lines where stderr is not a terminal (a Slurm or CI log): one per tenth of
// the run plus one after 30 s without a line, never one per scan (issue 25).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "progress.h"

namespace {

// The updates of `total` scans, one every `scan_s` seconds, for which a line is due.
std::vector<std::size_t> linesAt(std::size_t total, double scan_s) {
  cfear::cli::PlainProgressSchedule schedule(total);
  std::vector<std::size_t> printed;
  for (std::size_t done = 1; done <= total; ++done)
    if (schedule.due(done, scan_s * static_cast<double>(done))) printed.push_back(done);
  return printed;
}

TEST(Progress, AFastRunLogsEveryTenth) {
  // 1000 scans in 10 s: the first scan, then 100, 200, ... 1000.
  EXPECT_EQ(linesAt(1000, 0.01),
            (std::vector<std::size_t>{1, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000}));
  // Fewer scans than tenths: each scan that starts a tenth, the last one included.
  EXPECT_EQ(linesAt(3, 0.01), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_TRUE(linesAt(0, 0.01).empty());
}

TEST(Progress, ASlowRunLogsAtLeastEvery30Seconds) {
  // 1000 scans at 1 s each: a tenth takes 100 s, so a line also after 30 s without one.
  const auto printed = linesAt(1000, 1.0);
  EXPECT_EQ(std::vector<std::size_t>(printed.begin(), printed.begin() + 6),
            (std::vector<std::size_t>{1, 31, 61, 91, 100, 130}));
  for (std::size_t i = 1; i < printed.size(); ++i) {
    EXPECT_LE(printed[i] - printed[i - 1], 30u) << i;  // never silent for more than 30 s
  }
  EXPECT_EQ(printed.back(), 1000u);
  EXPECT_LT(printed.size(), 45u);  // about 1000 / 30 + 10, not 1000
}

TEST(Progress, ToAFilePlainLinesWithoutCarriageReturns) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    cfear::cli::Progress progress(500, "converting", false, log);
    for (std::size_t done = 1; done <= 500; ++done) progress.update(done);
    progress.finish();
  }
  std::rewind(log);
  std::string text;
  for (int c; (c = std::fgetc(log)) != EOF;) text += static_cast<char>(c);
  std::fclose(log);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos;
       start = end + 1)
    lines.push_back(text.substr(start, end - start));
  ASSERT_EQ(lines.size(), 11u) << text;  // 1, 50, 100, ... 500; 500 updates in well under 30 s
  EXPECT_EQ(lines[0].rfind("converting 1/500 (0%)  ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("converting 50/500 (10%)  ", 0), 0u) << lines[1];
  EXPECT_EQ(lines[10].rfind("converting 500/500 (100%)  ", 0), 0u) << lines[10];
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, QuietWritesNothing) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  cfear::cli::Progress progress(10, "odometry", true, log);
  for (std::size_t done = 1; done <= 10; ++done) progress.update(done);
  progress.finish();
  EXPECT_EQ(std::ftell(log), 0L);
  std::fclose(log);
}

}  // namespace
