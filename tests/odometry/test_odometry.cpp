// RadarOdometry end to end: every preset on the 10 real Oxford scan pairs (against the
// authors' own code on the same scans), a simulated 2 km urban drive, and a simulated tunnel,
// where the along-track motion is unobservable and must come from the constant-velocity guess.
// Bounds are about 25 % above the figures measured at commit time, which stand beside them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/pair_accuracy.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/sim/simulated_sequence.h"
#include "oxford_fixture.h"

namespace {

struct PresetBound {
  const char* preset;
  double measured_m, measured_deg;  // mean error per pair, measured
  double bound_m, bound_deg;        // about 1.25 times that
};

// Mean relative pose error per consecutive pair against the real ground truth (for planar
// poses |t(dGT^-1 dEst)| is the difference of the two motions' translations).
cfear::TrajectoryErrors realPairErrors(const cfear::test::OxfordScans& data,
                                       const std::string& preset) {
  cfear::RadarOdometry odometry(cfear::presetConfig(preset));
  for (const auto& scan : data.scans) odometry.process(scan);
  return cfear::trajectoryErrors(*data.sequence->groundTruth(), odometry.trajectory());
}

class RealOxfordPairs : public ::testing::TestWithParam<PresetBound> {
 protected:
  static void SetUpTestSuite() {
    if (cfear::test::haveData("oxford_tiny")) data_ = new cfear::test::OxfordScans;
  }
  static void TearDownTestSuite() {
    delete data_;
    data_ = nullptr;
  }
  void SetUp() override { CFEAR_REQUIRE_DATA("oxford_tiny"); }
  static cfear::test::OxfordScans* data_;
};
cfear::test::OxfordScans* RealOxfordPairs::data_ = nullptr;

TEST_P(RealOxfordPairs, MeanErrorPerPairWithinBound) {
  const PresetBound& b = GetParam();
  const cfear::TrajectoryErrors e = realPairErrors(*data_, b.preset);
  std::printf("%s: mean error per pair %.4f m / %.4f deg (measured at commit %.4f / %.4f)\n",
              b.preset, e.rpe_mean_m, e.rpe_mean_deg, b.measured_m, b.measured_deg);
  EXPECT_LT(e.rpe_mean_m, b.bound_m);
  EXPECT_LT(e.rpe_mean_deg, b.bound_deg);
}

INSTANTIATE_TEST_SUITE_P(Presets, RealOxfordPairs,
                         ::testing::Values(PresetBound{"cfear-1", 0.0855, 0.0992, 0.107, 0.124},
                                           PresetBound{"cfear-2", 0.0801, 0.0964, 0.101, 0.121},
                                           PresetBound{"cfear-3", 0.0931, 0.1157, 0.117, 0.145},
                                           PresetBound{"cfear-3-p2d", 0.0785, 0.1015, 0.099, 0.127},
                                           PresetBound{"cfear-ctf", 0.0810, 0.0952, 0.102, 0.119},
                                           PresetBound{"cfear-ctf-s10", 0.0818, 0.1029, 0.103,
                                                       0.129}),
                         [](const auto& info) {
                           std::string name = info.param.preset;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// The authors' code on these very scans: 0.090 m / 0.107 deg (CFEAR-3 P2D, 4 keyframes) and
// 0.084 m / 0.106 deg (10 keyframes, Cauchy). Ours must be no worse.
TEST_F(RealOxfordPairs, NoWorseThanTheAuthorsCodeOnTheSameScans) {
  const cfear::TrajectoryErrors p2d = realPairErrors(*data_, "cfear-3-p2d");
  EXPECT_LE(p2d.rpe_mean_m, 0.090);
  EXPECT_LE(p2d.rpe_mean_deg, 0.107);
  const cfear::TrajectoryErrors s10 = realPairErrors(*data_, "cfear-ctf-s10");
  EXPECT_LE(s10.rpe_mean_m, 0.084);
  EXPECT_LE(s10.rpe_mean_deg, 0.106);
}

// On the real Oxford scans every registration constrains every direction: no scan is low
// confidence (the bound: at most 1 %).
TEST_F(RealOxfordPairs, NoScanIsLowConfidence) {
  for (const char* preset : {"cfear-ctf-s10", "cfear-3-p2d"}) {
    cfear::RadarOdometry odometry(cfear::presetConfig(preset));
    for (const auto& scan : data_->scans)
      EXPECT_FALSE(odometry.process(scan).lowConfidence()) << preset << " " << scan.name;
  }
}

// A simulated drive through a preset: its drift, fallbacks, gross pairs (consecutive poses
// off by more than 1 m or 2 degrees) and low-confidence scans, and whether every pose is
// finite; printed as docs/motorway.md quotes it.
struct Drive {
  cfear::DriftResult drift;
  std::size_t fallbacks = 0, scans = 0;
  bool finite = true;
  std::vector<char> gross, low_confidence;
  std::size_t grossFrom(std::size_t first) const {
    std::size_t n = 0;
    for (std::size_t i = first; i < gross.size(); ++i) n += gross[i] != 0;
    return n;
  }
};
Drive driveThrough(const cfear::sim::SimulationParams& params, const cfear::OdometryConfig& config,
                   const std::string& what) {
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(config);
  Drive d;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const cfear::ScanReport r = odometry.process(sim.read(i));
    d.fallbacks += r.fallback;
    d.low_confidence.push_back(r.lowConfidence());
  }
  d.scans = odometry.trajectory().size();
  for (const auto& p : odometry.trajectory()) d.finite = d.finite && p.pose.allFinite();
  d.drift = cfear::kittiDrift(*sim.groundTruth(), odometry.trajectory());
  d.gross = cfear::grossPairs(odometry.trajectory(), *sim.groundTruth());
  std::printf(
      "simulated %s, %s: %.3f %% / %.3f deg/100m, %zu fallbacks, %zu gross pairs (%zu from scan "
      "20) of %zu scans\n",
      what.c_str(), config.preset.c_str(), d.drift.translation_percent,
      d.drift.rotation_deg_per_100m, d.fallbacks, d.grossFrom(1), d.grossFrom(20), sim.size());
  EXPECT_EQ(d.scans, sim.size());
  return d;
}
Drive driveThrough(cfear::sim::Scene scene, double length_m, const std::string& what,
                   std::uint32_t seed = 7, const std::string& preset = "cfear-ctf-s10") {
  cfear::sim::SimulationParams params;
  params.scene = scene;
  params.length_m = length_m;
  params.seed = seed;
  return driveThrough(params, cfear::presetConfig(preset), what);
}

// Measured at commit: 0.318 % / 0.088 deg/100 m, no fallback.
TEST(SimulatedDrive, UrbanTwoKilometresDriftWithinBound) {
  const Drive d = driveThrough(cfear::sim::Scene::kUrban, 2000, "2 km urban");
  ASSERT_FALSE(d.drift.segments.empty());
  EXPECT_LT(d.drift.translation_percent, 0.40);
  EXPECT_LT(d.drift.rotation_deg_per_100m, 0.11);
  EXPECT_EQ(d.fallbacks, 0u);
}

// The realistic motorway (traffic in both carriageways, 23-31 m/s, from a standing start):
// seeds 8 and 9 lost the motion before the slide along the azimuth peaks (115 % and 109 %
// drift, the estimate standing still, then matching a car beside it as static). Now both
// presets keep it, with no gross pair once the start has settled (docs/motorway.md, "The
// issue's targets").
TEST(SimulatedDrive, MotorwayKeepsTheMotion) {
  struct Case {
    std::uint32_t seed;
    const char* preset;
  };
  for (const Case c :
       {Case{8, "cfear-ctf-s10"}, Case{9, "cfear-ctf-s10"}, Case{9, "cfear-3-p2d"}}) {
    const Drive d = driveThrough(cfear::sim::Scene::kMotorway, 2000,
                                 "2 km motorway seed " + std::to_string(c.seed), c.seed, c.preset);
    EXPECT_TRUE(d.finite);
    ASSERT_FALSE(d.drift.segments.empty());
    EXPECT_LT(d.drift.translation_percent, 1.5) << c.seed << " " << c.preset;  // 0.69-0.86 %
    EXPECT_LT(d.drift.rotation_deg_per_100m, 0.3) << c.seed << " " << c.preset;
    EXPECT_EQ(d.grossFrom(20), 0u) << c.seed << " " << c.preset;
  }
}

// The per-scan confidence says when the estimate cannot be trusted: on a drive that loses the
// motion (the motorway with CFEAR alone, no slide) it flags at least 90 % of the gross pairs;
// on the urban drive, which never loses it, none of the scans (the bound is 1 %).
TEST(SimulatedDrive, LowConfidenceFlagsTheGrossPairsAndNothingWhereAllIsWell) {
  cfear::sim::SimulationParams motorway;
  motorway.scene = cfear::sim::Scene::kMotorway;
  motorway.length_m = 800;
  motorway.seed = 9;
  cfear::OdometryConfig cfear_alone = cfear::presetConfig("cfear-ctf-s10");
  cfear_alone.registration.slide_along_points = false;
  const Drive lost = driveThrough(motorway, cfear_alone, "800 m motorway seed 9, no slide");
  const cfear::FlagDetection found = cfear::flagDetection(lost.low_confidence, lost.gross, 1);
  std::printf("gross pairs %zu, flagged %zu; scans %zu, flagged %zu\n", found.gross,
              found.gross_flagged, found.scans, found.flagged);
  ASSERT_GT(found.gross, 50u);  // it does lose the motion
  EXPECT_GE(found.gross_flagged, 0.9 * found.gross);

  const Drive urban = driveThrough(cfear::sim::Scene::kUrban, 2000, "2 km urban");
  const cfear::FlagDetection quiet = cfear::flagDetection(urban.low_confidence, urban.gross, 1);
  EXPECT_EQ(quiet.gross, 0u);
  EXPECT_LE(quiet.flagged, quiet.scans / 100);  // measured: none
}

// The highway stress test (guard rails with posts every 4 m, the city drive's turns and
// stops): CFEAR's surface points lose the motion along the rails (28.8 % drift on 2 km, 447
// scans falling back to the guess); with the weak direction taken from the azimuth peaks
// (slide_along.h, on by default) it drifts below the 1.5 %.
TEST(SimulatedDrive, HighwayDriftsLittleWhenThePointsFixTheWeakDirection) {
  const Drive d = driveThrough(cfear::sim::Scene::kHighway, 2000, "2 km highway");
  ASSERT_FALSE(d.drift.segments.empty());
  EXPECT_LT(d.drift.translation_percent, 1.5);    // measured 0.50 %
  EXPECT_LT(d.drift.rotation_deg_per_100m, 0.2);  // measured 0.119
  EXPECT_LT(d.fallbacks, d.scans / 8);            // measured 3 of 893
  EXPECT_EQ(d.grossFrom(20), 0u);
}

// A 400 m tunnel along x. Across it and in heading the estimate must hold (bounds 25 % above
// the measured worst errors); along it nothing is observable, so on a degenerate scan the
// along-track step is the constant-velocity guess's, and the cross-track and heading the
// registration's. The azimuth peaks may slide it along the tunnel (slide_along.h) only where
// they show a clear peak; in a smooth tunnel the only returns off the walls are noise and the
// walls' sidelobes, which sit where the sensor is and at the standing start (keyframes all
// near one place) can peak clearly: this tunnel's first scans slide on them three times, and
// the along-track estimate, unobservable anyway, then runs at another speed; the heading holds,
// and the cross-track error grows to 0.30 m where the wrong along-track speed distorts the
// motion compensation (docs/motorway.md, "What is not solved").
TEST(SimulatedDrive, TunnelTakesOnlyTheAlongTrackMotionFromTheGuess) {
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::Scene::kCorridor;
  params.length_m = 400;
  const cfear::sim::SimulatedSequence sim(params);
  const cfear::OdometryConfig config = cfear::presetConfig("cfear-ctf-s10");
  for (const bool slide : {false, true}) {
    cfear::OdometryConfig c = config;
    c.registration.slide_along_points = slide;
    cfear::RadarOdometry odometry(c);
    std::size_t degenerate = 0, slid = 0;
    double worst_along_vs_guess = 0, worst_lateral = 0, worst_heading = 0;
    const auto& gt = *sim.groundTruth();
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const cfear::ScanReport r = odometry.process(sim.read(i));
      const cfear::Se2 g = cfear::Se2::fromMatrix(gt[i].pose);
      worst_lateral = std::max(worst_lateral, std::abs(r.pose.y_m - g.y_m));
      worst_heading =
          std::max(worst_heading, cfear::degreesFromRadians(std::abs(r.pose.yaw_rad - g.yaw_rad)));
      if (r.reason != cfear::StopReason::kDegenerate) continue;
      ++degenerate;
      const double along = std::abs(r.pose.x_m - r.guess.x_m);
      if (!r.fallback) {  // slid: within the window of the guess
        ++slid;
        EXPECT_LE(along, 1.5 + 1e-3);
        continue;
      }
      worst_along_vs_guess = std::max(worst_along_vs_guess, along);
    }
    std::printf(
        "tunnel 400 m, slide %d: %zu of %zu scans degenerate, %zu slid; along-track off the guess "
        "by at most %.2e m where not; worst lateral error %.3f m, heading %.3f deg\n",
        slide, degenerate, sim.size(), slid, worst_along_vs_guess, worst_lateral, worst_heading);
    EXPECT_GT(degenerate, sim.size() / 2);
    if (!slide) {
      EXPECT_EQ(slid, 0u);
    }
    EXPECT_LE(slid, degenerate / 20);  // measured 3 of 165
    // The unconstrained direction is the tunnel's axis to within the tilt of the matched
    // normals: along x the pose equals the guess to a few millimetres (measured 3.3 mm) where
    // the registration moves it across by centimetres.
    EXPECT_LT(worst_along_vs_guess, slide ? 6.5e-3 : 4e-3);  // measured 3.3 mm both
    EXPECT_LT(worst_lateral, slide ? 0.38 : 0.072);          // measured 0.30 and 0.046 m
    EXPECT_LT(worst_heading, 0.68);                          // measured 0.542 deg
  }
}

}  // namespace
