// RadarOdometry end to end: the 10 real Oxford scan pairs for every preset (against the
// authors' own code on the same scans), a simulated 2 km urban drive, the corridor, and
// the plausibility fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/odometry/config_text.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/sim/simulated_sequence.h"
#include "oxford_fixture.h"

namespace {

struct PairErrors {
  double mean_m = 0, mean_deg = 0;
};

PairErrors runOnOxford(const cfear::test::OxfordScans& data, const std::string& preset,
                       bool print) {
  cfear::RadarOdometry odometry(cfear::presetConfig(preset));
  for (const auto& scan : data.scans) odometry.process(scan);
  const auto& est = odometry.trajectory();
  PairErrors e;
  if (print) std::printf("%s: pair error (m, deg):", preset.c_str());
  for (std::size_t i = 1; i < est.size(); ++i) {
    const cfear::Se2 m = cfear::Se2::fromMatrix(cfear::rigidInverse(est[i - 1].pose) * est[i].pose);
    const cfear::Se2 g = data.groundTruthMotion(i);
    const double et = std::hypot(m.x_m - g.x_m, m.y_m - g.y_m),
                 er = std::abs(m.yaw_rad - g.yaw_rad) * 180 / M_PI;
    if (print) std::printf(" %.3f/%.3f", et, er);
    e.mean_m += et / (est.size() - 1);
    e.mean_deg += er / (est.size() - 1);
  }
  if (print) std::printf("  mean %.3f m %.3f deg\n", e.mean_m, e.mean_deg);
  return e;
}

TEST(Odometry, EveryPresetOnTheTenRealOxfordPairs) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::OxfordScans data;
  for (const auto& preset : cfear::presetNames()) {
    const PairErrors e = runOnOxford(data, preset, true);
    EXPECT_LT(e.mean_m, 0.2) << preset;
    EXPECT_LT(e.mean_deg, 0.3) << preset;
  }
  // The authors' code on these very scans: 0.090 m / 0.107 deg (CFEAR-3 P2D, 4 keyframes)
  // and 0.084 m / 0.106 deg (10 keyframes, Cauchy). Ours must be no worse.
  const PairErrors p2d = runOnOxford(data, "cfear-3-p2d", false);
  EXPECT_LE(p2d.mean_m, 0.090);
  EXPECT_LE(p2d.mean_deg, 0.107);
  const PairErrors s10 = runOnOxford(data, "cfear-ctf-s10", false);
  EXPECT_LE(s10.mean_m, 0.084);
  EXPECT_LE(s10.mean_deg, 0.106);
}

TEST(Odometry, SimulatedUrbanDriveDriftsLessThanOnePointFivePercent) {
  cfear::sim::SimulationParams params;
  params.length_m = 2000;
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-ctf-s10"));
  std::size_t fallbacks = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) fallbacks += odometry.process(sim.read(i)).fallback;
  const cfear::DriftResult drift = cfear::kittiDrift(*sim.groundTruth(), odometry.trajectory());
  std::printf(
      "simulated 2 km urban, cfear-ctf-s10: %.2f %% / %.2f deg/100m, %zu fallbacks of %zu scans\n",
      drift.translation_percent, drift.rotation_deg_per_100m, fallbacks, sim.size());
  ASSERT_FALSE(drift.segments.empty());
  EXPECT_LT(drift.translation_percent, 1.5);
}

TEST(Odometry, CorridorStaysBoundedAndIsReportedDegenerate) {
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::Scene::kCorridor;
  params.length_m = 400;
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-ctf-s10"));
  std::size_t degenerate = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    degenerate += odometry.process(sim.read(i)).reason == cfear::StopReason::kDegenerate;
  const auto& est = odometry.trajectory();
  const auto& gt = *sim.groundTruth();
  // The tunnel runs along x. Along it nothing is observable (every scan looks the same), so
  // that error is reported, not bounded; across it and in heading the estimate must hold.
  double worst_lateral = 0, worst_heading = 0, along = 0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const auto e = cfear::Se2::fromMatrix(est[i].pose), g = cfear::Se2::fromMatrix(gt[i].pose);
    worst_lateral = std::max(worst_lateral, std::abs(e.y_m - g.y_m));
    worst_heading = std::max(worst_heading, std::abs(e.yaw_rad - g.yaw_rad) * 180 / M_PI);
    along = e.x_m - g.x_m;
  }
  std::printf(
      "corridor 400 m: %zu of %zu scans degenerate; worst lateral error %.2f m, heading %.2f deg; "
      "along-track error at the end %.1f m (unobservable)\n",
      degenerate, est.size(), worst_lateral, worst_heading, along);
  EXPECT_GT(degenerate, est.size() / 2);
  EXPECT_LT(worst_lateral, 1.0);
  EXPECT_LT(worst_heading, 2.0);
}

TEST(Odometry, RejectsNonIncreasingTimestamps) {
  cfear::sim::SimulationParams params;
  params.length_m = 50;
  params.max_scans = 3;
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-3-p2d"));
  const auto scan = sim.read(1);
  odometry.process(scan);
  EXPECT_THROW(odometry.process(scan), cfear::Error);
  EXPECT_THROW(cfear::presetConfig("cfear-9"), cfear::Error);
}

TEST(OdometryConfig, TextRoundTripAndErrors) {
  cfear::OdometryConfig c = cfear::presetConfig("cfear-2", cfear::DatasetKind::kMulran);
  EXPECT_EQ(c.filter.z_min, 70);
  EXPECT_EQ(c.max_keyframes, 3);
  EXPECT_EQ(c.registration.cost, cfear::CostType::kP2L);
  EXPECT_EQ(
      cfear::presetConfig("cfear-ctf", cfear::DatasetKind::kBoreas).registration.regularization,
      1.0);
  cfear::OdometryConfig d = cfear::presetConfig("cfear-ctf-s10");
  cfear::applyConfigText(cfear::configToText(c), "c.txt", d);
  EXPECT_EQ(cfear::configToText(c), cfear::configToText(d));
  try {
    cfear::applyConfigText("k = 12\nbogus = 3\n", "run.cfg", d);
    FAIL();
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.cfg:2: unknown parameter 'bogus'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(cfear::setConfigValue(d, "z_min", "abc"), cfear::Error);
  EXPECT_THROW(cfear::setConfigValue(d, "keyframes", "0"), cfear::Error);
}

}  // namespace
