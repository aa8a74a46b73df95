// The KITTI drift metric against the authors' own evaluation (radar_kitti_benchmark) of
// their published trajectories, and its edge cases.
#include <gtest/gtest.h>

#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/statistics.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/io/trajectory_io.h"
#include "test_data.h"

namespace {

struct Oracle {
  const char* dataset;
  double translation_percent, rotation_deg_per_100m;  // est/result.txt of each run
  double ate_m, rpe_m, rpe_deg;
};

class AuthorsEvaluation : public ::testing::TestWithParam<Oracle> {};

TEST_P(AuthorsEvaluation, ReproducesResultTxt) {
  const std::string base =
      std::string("cfear_eval_oracle/") + GetParam().dataset + "_cfear-3-p2d_job1/";
  CFEAR_REQUIRE_DATA(base + "est/01.txt");
  const auto gt = cfear::readTrajectory(cfear::test::dataPath(base + "gt/01.txt"),
                                        cfear::TrajectoryFormat::kKitti);
  const auto est = cfear::readTrajectory(cfear::test::dataPath(base + "est/01.txt"),
                                         cfear::TrajectoryFormat::kKitti);
  const auto drift = cfear::kittiDrift(gt, est);
  // Within 0.5 % relative of the authors' figures (in practice equal to all printed digits).
  EXPECT_NEAR(drift.translation_percent, GetParam().translation_percent,
              0.005 * GetParam().translation_percent);
  EXPECT_NEAR(drift.rotation_deg_per_100m, GetParam().rotation_deg_per_100m,
              0.005 * GetParam().rotation_deg_per_100m);
  const auto errors = cfear::trajectoryErrors(gt, est);
  EXPECT_NEAR(errors.ate_rmse_m, GetParam().ate_m, 0.005 * GetParam().ate_m);
  EXPECT_NEAR(errors.rpe_mean_m, GetParam().rpe_m, 0.005 * GetParam().rpe_m);
  EXPECT_NEAR(errors.rpe_mean_deg, GetParam().rpe_deg, 0.005 * GetParam().rpe_deg);
}

INSTANTIATE_TEST_SUITE_P(
    ThreeDatasets, AuthorsEvaluation,
    ::testing::Values(Oracle{"oxford", 1.17769, 0.43857, 48.06191, 0.04878, 0.67538},
                      Oracle{"mulran", 0.96944, 0.40891, 6.60255, 0.05766, 0.76448},
                      Oracle{"boreas", 0.79502, 0.34901, 158.41470, 0.08449, 0.77505}),
    [](const auto& info) { return std::string(info.param.dataset); });

TEST(DriftMetric, KnownAnswers) {
  // A straight 1 km drive sampled every 0.1 m; the estimate is 1 % too long: 1 % drift. (A
  // segment ends at the first frame beyond L, 0.1 m further, but is divided by L, as in
  // KITTI's devkit: hence the 0.1 % tolerance.)
  cfear::Trajectory gt, est;
  for (int i = 0; i <= 10000; ++i) {
    gt.push_back({i, cfear::Se2{0.1 * i, 0, 0}.matrix()});
    est.push_back({i, cfear::Se2{0.101 * i, 0, 0}.matrix()});
  }
  const auto d = cfear::kittiDrift(gt, est);
  ASSERT_FALSE(d.segments.empty());
  EXPECT_NEAR(d.translation_percent, 1.0, 1e-3);
  EXPECT_NEAR(d.rotation_deg_per_100m, 0.0, 1e-9);
  // A path shorter than 100 m has no segment: no figure rather than 0 %.
  const cfear::Trajectory short_gt(gt.begin(), gt.begin() + 500),
      short_est(est.begin(), est.begin() + 500);
  const auto short_drift = cfear::kittiDrift(short_gt, short_est);
  EXPECT_TRUE(short_drift.segments.empty());
  // Its figures are undefined (NaN), never the 0.000000 % a mean over no segment gave.
  EXPECT_TRUE(std::isnan(short_drift.translation_percent));
  EXPECT_TRUE(std::isnan(short_drift.rotation_deg_per_100m));
  EXPECT_THROW(cfear::kittiDrift(gt, short_est), cfear::Error);
  // Pooled over sequences (pyboreas), a short sequence is left out, not counted as 0 %.
  const auto pooled = cfear::overallDrift({d, short_drift, d}, cfear::DriftPooling::kSequences);
  EXPECT_NEAR(pooled.translation_percent, 1.0, 1e-3);
  EXPECT_TRUE(std::isnan(
      cfear::overallDrift({short_drift}, cfear::DriftPooling::kSegments).translation_percent));
}

// Pooled over one sequence, both ways of pooling give that sequence's own figures, in its
// units (% and deg/100m): an estimate turning 0.1 degree more every 10 m than the truth.
TEST(DriftMetric, PoolingOneSequenceGivesItsOwnFigures) {
  cfear::Trajectory gt, est;
  for (int i = 0; i <= 5000; ++i) {
    gt.push_back({i, cfear::Se2{0.1 * i, 0, 0}.matrix()});
    est.push_back({i, cfear::Se2{0.1 * i, 0, cfear::radiansFromDegrees(1e-4) * i}.matrix()});
  }
  const auto d = cfear::kittiDrift(gt, est);
  ASSERT_GT(d.rotation_deg_per_100m, 0.05);
  for (const auto pooling : {cfear::DriftPooling::kSegments, cfear::DriftPooling::kSequences}) {
    const auto all = cfear::overallDrift({d}, pooling);
    EXPECT_NEAR(all.translation_percent, d.translation_percent, 1e-12);
    EXPECT_NEAR(all.rotation_deg_per_100m, d.rotation_deg_per_100m, 1e-12);
    EXPECT_EQ(all.segments, d.segments.size());
  }
}

// What the evaluation refuses: each of these gave NaN, inf or a plausible number.
TEST(DriftMetric, RefusesWhatIsNotATrajectoryOrASegment) {
  cfear::Trajectory gt;
  for (int i = 0; i <= 2000; ++i) gt.push_back({i, cfear::Se2{0.1 * i, 0, 0}.matrix()});
  const auto refused = [&](const cfear::Trajectory& est, const std::vector<double>& lengths,
                           int step = 10) {
    return cfear::test::errorOf([&] { cfear::kittiDrift(gt, est, step, lengths); });
  };
  EXPECT_EQ(refused(gt, {100}), "no error");
  EXPECT_NE(refused(gt, {0}).find("segment length 0"), std::string::npos);
  EXPECT_NE(refused(gt, {-100}).find("segment length"), std::string::npos);
  EXPECT_NE(refused(gt, {NAN}).find("segment length"), std::string::npos);
  EXPECT_NE(refused(gt, {}).find("no segment length"), std::string::npos);
  EXPECT_NE(refused(gt, {100}, 0).find("step"), std::string::npos);
  cfear::Trajectory zeros = gt, far = gt, nan = gt, scaled = gt;
  for (auto& p : zeros) p.pose.setZero();
  for (auto& p : far) p.pose(0, 3) += 1e306;
  nan[7].pose(1, 3) = NAN;
  scaled[3].pose.topLeftCorner<3, 3>() *= 2.0;
  EXPECT_NE(refused(zeros, {100}).find("estimate pose 0: the rotation is not orthonormal"),
            std::string::npos);
  EXPECT_NE(refused(far, {100}).find("over 1e8 m"), std::string::npos);
  EXPECT_NE(refused(nan, {100}).find("estimate pose 7: holds a NaN"), std::string::npos);
  EXPECT_NE(refused(scaled, {100}).find("estimate pose 3"), std::string::npos);
  EXPECT_NE(cfear::test::errorOf([&] { cfear::trajectoryErrors(gt, nan); }).find("holds a NaN"),
            std::string::npos);
  EXPECT_NE(cfear::test::errorOf([&] { cfear::trajectoryErrors({}, {}); }).find("no poses"),
            std::string::npos);
}

}  // namespace

// The summaries' p99 (cfear_odometry, the benchmarks): nearest rank, so a single spike in 100
// scans is not the p99, two are.
TEST(Statistics, NearestRankPercentileAndMedian) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // 1..100, shuffled order does not matter
  EXPECT_EQ(cfear::percentileOf(v, 99), 99.0);
  EXPECT_EQ(cfear::percentileOf(v, 100), 100.0);
  EXPECT_EQ(cfear::percentileOf(v, 50), 50.0);
  EXPECT_EQ(cfear::percentileOf(v, 0), 1.0);
  EXPECT_EQ(cfear::medianOf(v), 51.0);  // the upper median of an even count
  std::vector<double> spikes(100, 1.0);
  spikes[7] = 30;
  EXPECT_EQ(cfear::percentileOf(spikes, 99), 1.0);
  spikes[60] = 20;
  EXPECT_EQ(cfear::percentileOf(spikes, 99), 20.0);
  EXPECT_EQ(cfear::percentileOf({4.0}, 99), 4.0);
  EXPECT_TRUE(std::isnan(cfear::percentileOf({}, 99)));
  EXPECT_TRUE(std::isnan(cfear::percentileOf(v, 101)));
  EXPECT_TRUE(std::isnan(cfear::percentileOf(v, std::nan(""))));
}
