// What the figures put on their axes (issue 25), as the plotting code computes it: whole-number
// ticks for an integer parameter, enough labels on log axes, the timing plot's y range against
// spikes, the keyframe map's scale bar, and why a results folder gets no drift figure.
#include <gtest/gtest.h>

#include <cmath>

#include "cfear/render/figures.h"
#include "cfear/render/plot_scales.h"

namespace {

using cfear::render::AxisTicks;
using Strings = std::vector<std::string>;
using Values = std::vector<double>;

// Positions compared to the digits the labels print.
void expectTicks(const AxisTicks& t, const Values& positions, const Strings& labels) {
  ASSERT_EQ(t.positions.size(), positions.size()) << ::testing::PrintToString(t.labels);
  for (std::size_t i = 0; i < positions.size(); ++i)
    EXPECT_NEAR(t.positions[i], positions[i], 1e-9 * std::abs(positions[i])) << i;
  EXPECT_EQ(t.labels, labels);
}

TEST(PlotScales, AnIntegerParameterGetsWholeNumberTicks) {
  // The study's max_keyframes axis: values 1, 4, 10 padded by 5 % of the span (as
  // renderLinePlot pads it); VTK put ticks at 1, 1.5, 2, 2.5 ...
  expectTicks(cfear::render::linearTicks(0.55, 10.45, true), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10},
              {"1", "2", "3", "4", "5", "6", "7", "8", "9", "10"});
  // Two values: still whole numbers only, never 1.5.
  expectTicks(cfear::render::linearTicks(0.95, 2.05, true), {1, 2}, {"1", "2"});
  // A wide integer axis steps by a 1-2-5 number.
  expectTicks(cfear::render::linearTicks(-5, 105, true), {0, 20, 40, 60, 80, 100},
              {"0", "20", "40", "60", "80", "100"});
  // Not an integer parameter: half steps are fine, and printed with their decimal.
  expectTicks(cfear::render::linearTicks(0.55, 2.45, false),
              {0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4},
              {"0.6", "0.8", "1.0", "1.2", "1.4", "1.6", "1.8", "2.0", "2.2", "2.4"});
  expectTicks(cfear::render::linearTicks(0, 2.75, false), {0, 0.5, 1, 1.5, 2, 2.5},
              {"0.0", "0.5", "1.0", "1.5", "2.0", "2.5"});
  EXPECT_TRUE(cfear::render::linearTicks(1, 1, true).positions.empty());  // VTK's own then
  EXPECT_TRUE(cfear::render::linearTicks(0, NAN, true).positions.empty());
}

TEST(PlotScales, LogAxesLabelEnoughTicksToReadThePointsOff) {
  // The study's accuracy figure: times 0.58-2.72 ms padded by 1.6 (VTK labelled 0.5 and 1).
  expectTicks(cfear::render::logTicks(0.579 / 1.6, 2.718 * 1.6),
              {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2, 3, 4},
              {"0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1", "2", "3", "4"});
  // Two decades: 1, 2 and 5 in each (1 to 9 would be 18 labels).
  expectTicks(cfear::render::logTicks(0.15, 30), {0.2, 0.5, 1, 2, 5, 10, 20},
              {"0.2", "0.5", "1", "2", "5", "10", "20"});
  // Many decades: powers of ten only, every n-th when there are more than 15.
  expectTicks(cfear::render::logTicks(0.9e-3, 1.1e4), {1e-3, 1e-2, 1e-1, 1, 10, 100, 1e3, 1e4},
              {"0.001", "0.01", "0.1", "1", "10", "100", "1000", "10000"});
  const AxisTicks wide = cfear::render::logTicks(1e-20, 1e20);  // 40 decades: every 3rd
  ASSERT_EQ(wide.positions.size(), 13u);
  EXPECT_EQ(wide.labels.front(), "1e-18");
  EXPECT_EQ(wide.labels[6], "1");
  EXPECT_EQ(wide.labels.back(), "1e+18");
  // Under a factor of 2: linear ticks inside the range.
  expectTicks(cfear::render::logTicks(1.1, 1.9), {1.2, 1.4, 1.6, 1.8},
              {"1.2", "1.4", "1.6", "1.8"});
  EXPECT_TRUE(cfear::render::logTicks(0, 10).positions.empty());
}

TEST(PlotScales, TimingRangeShowsTheBulkAndCountsTheSpikes) {
  // 960 scans at 1 ms and 40 preempted ones (4 %) at 25 ms: y up to 2 x the 90th percentile.
  Values totals(960, 1.0);
  totals.insert(totals.end(), 40, 25.0);
  const cfear::render::BulkRange r = cfear::render::bulkRange(totals);
  EXPECT_DOUBLE_EQ(r.top, 2.0);
  EXPECT_EQ(r.above, 40u);
  EXPECT_DOUBLE_EQ(r.max, 25.0);
  EXPECT_EQ(cfear::render::timingTitle(r, totals.size()),
            "Time per scan, stage by stage (y cut at 2 x the 90th percentile of the total: 40 of "
            "1000 scans above, up to 25.0 ms)");
  // No spike: the whole range, and the plain title.
  const cfear::render::BulkRange even = cfear::render::bulkRange({1.0, 1.5, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(even.top, 3.15);
  EXPECT_EQ(even.above, 0u);
  EXPECT_EQ(cfear::render::timingTitle(even, 4), "Time per scan, stage by stage");
  // The nearest rank: the 90th percentile of 1..10 is 9, so 10 is not above 18.
  EXPECT_EQ(cfear::render::bulkRange({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}).above, 0u);
  EXPECT_DOUBLE_EQ(cfear::render::bulkRange({}).top, 1.0);
}

TEST(PlotScales, ScaleBarIsA125LengthOfAtMostAFifthOfTheMap) {
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(1428), 200);  // the 2 km demo's map
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(1000), 200);
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(480), 50);
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(300), 50);
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(140), 20);
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(9), 1);
  EXPECT_DOUBLE_EQ(cfear::render::scaleBarLength_m(3), 0.5);
}

cfear::Trajectory straight(std::size_t poses, double step_m) {
  cfear::Trajectory t(poses);
  for (std::size_t i = 0; i < poses; ++i) t[i].pose(0, 3) = step_m * static_cast<double>(i);
  return t;
}

TEST(PlotScales, WhyAResultsFolderHasNoDriftFigure) {
  cfear::render::FigureInputs in;
  in.estimate = straight(61, 1.0);
  EXPECT_EQ(cfear::render::whyNoDriftFigure(in), "no ground truth");
  in.ground_truth = straight(61, 1.0);
  EXPECT_EQ(cfear::render::whyNoDriftFigure(in),
            "the ground-truth path is 60 m, shorter than the drift metric's first 100 m segment");
  in.ground_truth = straight(50, 1.0);
  EXPECT_EQ(cfear::render::whyNoDriftFigure(in), "the ground truth has 50 poses, the estimate 61");
  in.estimate = straight(151, 1.0);
  in.ground_truth = straight(151, 1.0);
  EXPECT_EQ(cfear::render::whyNoDriftFigure(in), "");  // 150 m: drawn
}

}  // namespace
