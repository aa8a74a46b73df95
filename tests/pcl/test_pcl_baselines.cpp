// The PCL baselines of cfear_compare as ScanMatchers: ICP, GICP and NDT recover the 10 real
// Oxford scan-pair motions (against the ground truth) from a perturbed guess; NDT-2D at
// PCL's default Newton step diverges even on a scan registered to itself (the finding
// docs/performance.md reports), a damped step keeps it near; the keyframe FIFO and bad input
// behave; and the odometry pipeline runs with a PCL matcher in place of CFEAR's. On the simulated
// highway, CFEAR's estimate snaps to multiples of its 3 m grid where ICP does not, and the
// slide along the k-strongest points undoes it (the reading of cfear_compare's highway table
// in docs/performance.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfear/angles.h"
#include "cfear/baselines/pcl_baseline_matcher.h"
#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/pcl/point_to_distribution_registration.h"
#include "cfear/sim/simulated_sequence.h"
#include "oxford_fixture.h"

namespace {

using cfear::PclInput;
using cfear::PclMatcherParams;
using cfear::PclMethod;

struct PairError {
  double mean_m = 0, mean_deg = 0;
  int failures = 0;
  double source_points = 0;  // mean size of the registered scan as PCL sees it
};

// Scan i against scan i-1 as the one keyframe, from the ground truth off by 0.5 m, 0.3 m, 1 deg.
PairError registerPairs(const cfear::test::OxfordScans& data, const PclMatcherParams& params) {
  PairError e;
  for (std::size_t i = 1; i < data.scans.size(); ++i) {
    const auto matcher = cfear::makePclMatcher(params);
    const cfear::Se2 gt = data.groundTruthMotion(i);
    const cfear::test::ScanData previous = data.data(i - 1), current = data.data(i);
    matcher->addKeyframe(previous.view(), {0, 0, 0});
    const cfear::MatchResult r =
        matcher->match(current.view(), {gt.x_m + 0.5, gt.y_m - 0.3, gt.yaw_rad + cfear::kPi / 180});
    e.failures += !r.converged;
    e.source_points += r.correspondences / 10.0;  // the PCL matchers report the source size here
    e.mean_m += std::hypot(r.pose.x_m - gt.x_m, r.pose.y_m - gt.y_m) / 10;
    e.mean_deg += cfear::degreesFromRadians(std::abs(r.pose.yaw_rad - gt.yaw_rad)) / 10;
  }
  std::printf("%s, %s: %.3f m, %.3f deg, %d failures, %.0f points per scan\n",
              cfear::pclMethodName(params.method).c_str(), cfear::pclSettingText(params).c_str(),
              e.mean_m, e.mean_deg, e.failures, e.source_points);
  return e;
}

// Bounds 25 % above the errors measured at commit, which stand beside them.
TEST(PclBaselines, IcpGicpAndNdtRecoverTheRealOxfordPairMotions) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::OxfordScans data;
  struct Case {
    PclMatcherParams params;
    double bound_m, bound_deg;
  };
  for (const Case& c : {
           Case{cfear::pclSetting(PclMethod::kIcp, PclInput::kFilteredPoints, 2), 0.129, 0.123},
           Case{cfear::pclSetting(PclMethod::kIcp, PclInput::kSurfacePoints, 4), 0.324, 0.203},
           Case{cfear::pclSetting(PclMethod::kGicp, PclInput::kFilteredPoints, 2), 0.144, 0.129},
           Case{cfear::pclSetting(PclMethod::kNdt, PclInput::kFilteredPoints, 4), 0.098, 0.115},
       }) {  // measured 0.103/0.098, 0.259/0.162, 0.115/0.103, 0.078/0.092 (m/deg); guess 0.58 m
             // off
    const PairError e = registerPairs(data, c.params);
    EXPECT_EQ(e.failures, 0) << cfear::pclSettingText(c.params);
    EXPECT_LT(e.mean_m, c.bound_m) << cfear::pclSettingText(c.params);
    EXPECT_LT(e.mean_deg, c.bound_deg) << cfear::pclSettingText(c.params);
  }
}

TEST(PclBaselines, Ndt2dDivergesAtPclsDefaultStepOnAScanRegisteredToItself) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::OxfordScans data;
  const cfear::test::ScanData first = data.data(0);
  const cfear::MatcherScan scan = first.view();
  auto offsetAfter = [&](double step) {
    const auto matcher = cfear::makePclMatcher(
        cfear::pclSetting(PclMethod::kNdt2d, PclInput::kFilteredPoints, 2, step));
    matcher->addKeyframe(scan, {0, 0, 0});
    const cfear::MatchResult r = matcher->match(scan, {0.3, 0, 0});  // the answer is (0, 0, 0)
    EXPECT_TRUE(std::isfinite(r.pose.x_m) && std::isfinite(r.pose.yaw_rad));
    return std::hypot(r.pose.x_m, r.pose.y_m);
  };
  const double default_step = offsetAfter(1.0), damped = offsetAfter(0.03);
  std::printf("NDT-2D from 0.3 m off: ends %.2f m off (step 1), %.2f m off (step 0.03)\n",
              default_step, damped);
  EXPECT_GT(default_step, 1.0);  // PCL 1.13: undamped Newton on an indefinite Hessian
  EXPECT_LT(damped, 0.35);
}

TEST(PclBaselines, KeyframeFifoAndBadInput) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::OxfordScans data;
  const auto matcher =
      cfear::makePclMatcher(cfear::pclSetting(PclMethod::kIcp, PclInput::kFilteredPoints, 2));
  EXPECT_EQ(matcher->name(), "pcl-icp");
  EXPECT_FALSE(matcher->usesSurfacePoints());
  const cfear::test::ScanData first = data.data(0), second = data.data(1);
  const cfear::MatcherScan scan = first.view();
  const cfear::MatchResult none = matcher->match(scan, {1, 2, 0.1});
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.reason, cfear::StopReason::kInvalidInput);
  EXPECT_DOUBLE_EQ(none.pose.x_m, 1);
  matcher->addKeyframe(scan, {0, 0, 0});
  matcher->addKeyframe(second.view(), {2, 0, 0});
  EXPECT_EQ(matcher->keyframeCount(), 2u);
  // The FIFO is the matcher's: with room for one, a third keyframe pushes out both others.
  matcher->setKeyframeCapacity(1);
  matcher->addKeyframe(second.view(), {4, 0, 0});
  EXPECT_EQ(matcher->keyframeCount(), 1u);
  const cfear::test::ScanData none_at_all;
  const cfear::MatcherScan empty = none_at_all.view();
  EXPECT_EQ(matcher->match(empty, {0, 0, 0}).reason, cfear::StopReason::kTooFewCorrespondences);
  PclMatcherParams bad = cfear::pclSetting(PclMethod::kNdt, PclInput::kFilteredPoints, 2);
  bad.cell_m = -1;
  EXPECT_THROW(cfear::makePclMatcher(bad), cfear::Error);
}

TEST(PclBaselines, TheOdometryPipelineRunsWithAPclMatcher) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::OxfordScans data;
  const cfear::OdometryConfig pipeline = cfear::presetConfig("cfear-ctf-s10");
  cfear::RadarOdometry odometry(pipeline, cfear::makePclMatcher(cfear::pclSetting(
                                              PclMethod::kNdt, PclInput::kFilteredPoints, 4)));
  int fallbacks = 0;
  for (const auto& scan : data.scans) fallbacks += odometry.process(scan).fallback;
  EXPECT_TRUE(odometry.keyframeMap().empty());  // NDT on points: no surface points computed
  const auto& est = odometry.trajectory();
  ASSERT_EQ(est.size(), data.scans.size());
  double mean_m = 0;
  for (std::size_t i = 1; i < est.size(); ++i) {
    const cfear::Se2 m = cfear::Se2::fromMatrix(cfear::rigidInverse(est[i - 1].pose) * est[i].pose);
    const cfear::Se2 g = data.groundTruthMotion(i);
    mean_m += std::hypot(m.x_m - g.x_m, m.y_m - g.y_m) / 10;
  }
  std::printf("odometry with pcl-ndt (cell 4 m): %.3f m per pair, %d fallbacks\n", mean_m,
              fallbacks);
  EXPECT_EQ(fallbacks, 0);
  EXPECT_LT(mean_m, 0.087);  // measured 0.069 m (cfear_compare's table too)
  EXPECT_THROW(cfear::RadarOdometry(pipeline, nullptr), cfear::Error);
}

// Two straight guard rails: their surface points sit at grid positions of each scan's own
// 3 m grid, so registering one highway scan to the previous one, started from the true
// motion, pulls the along-track estimate to a multiple of 3 m. ICP on the filtered points
// stays with the truth.
// On the simulated highway CFEAR's 3 m grid cells merge posts and rail, and one scan
// registered to the one before from the true motion snaps towards a multiple of 3 m where ICP
// on the filtered points does not. Scan 21 is weakly constrained (the matched normals'
// spread below slide_max_spread): its azimuth peaks slide it back to the truth
// (slide_along.h), and without the slide it still snaps. Scan 401 is constrained enough not
// to be slid and still snaps pairwise (3.36 m to 3.00 m); against the odometry's ten
// keyframes the highway no longer drifts (test_odometry.cpp, SimulatedDrive.Highway*).
TEST(PclBaselines, OnTheSimulatedHighwayThePointsUndoCfearsSnapToItsGrid) {
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::Scene::kHighway;
  params.length_m = 2000;
  const cfear::sim::SimulatedSequence sim(params);
  const cfear::OdometryConfig config = cfear::presetConfig("cfear-ctf-s10");
  auto scanAt = [&](std::size_t i) {
    cfear::test::ScanData d;
    const cfear::PolarScan scan = sim.read(i);
    cfear::kStrongestPoints(scan, config.filter, d.points);
    d.features = cfear::gridSurfaceFeatures(d.points, config.features);
    d.timestamp_us = scan.timestamp_us;
    cfear::AzimuthPeakScratch scratch;  // the points the odometry slides, as it extracts them
    cfear::AzimuthPeakParams peaks = config.slide_points;
    peaks.z_min = config.filter.z_min;
    peaks.min_distance_m = config.filter.min_distance_m;
    cfear::azimuthPeaks(scan, peaks, d.peaks, scratch);
    return d;
  };
  const auto& gt = *sim.groundTruth();
  const std::size_t i = 21;  // 2.11 m per scan
  const cfear::Se2 motion =
      cfear::Se2::fromMatrix(cfear::rigidInverse(gt[i - 1].pose) * gt[i].pose);
  const cfear::test::ScanData previous_scan = scanAt(i - 1), current_scan = scanAt(i);
  const cfear::MatcherScan previous = previous_scan.view(), current = current_scan.view();
  double ends_at[2];
  for (const bool slide : {false, true}) {
    cfear::RegistrationParams registration = config.registration;
    registration.slide_along_points = slide;
    const auto cfear_matcher = cfear::makeCfearMatcher(registration);
    cfear_matcher->addKeyframe(previous, {0, 0, 0});
    ends_at[slide] = cfear_matcher->match(current, motion).pose.x_m;
  }
  const auto icp =
      cfear::makePclMatcher(cfear::pclSetting(PclMethod::kIcp, PclInput::kFilteredPoints, 2));
  icp->addKeyframe(previous, {0, 0, 0});
  const cfear::MatchResult theirs = icp->match(current, motion);
  std::printf(
      "highway scan %zu: moved %.2f m; from the truth CFEAR ends at %.2f m without the slide, "
      "%.2f m with it, ICP at %.2f m\n",
      i, motion.x_m, ends_at[0], ends_at[1], theirs.pose.x_m);
  EXPECT_LT(std::abs(theirs.pose.x_m - motion.x_m), 0.2);
  EXPECT_LT(std::abs(ends_at[0] - 3.0), std::abs(motion.x_m - 3.0) * 0.6);  // pulled towards 3 m
  EXPECT_LT(std::abs(ends_at[1] - motion.x_m), 0.1);                        // measured 0.02 m off
}

}  // namespace
