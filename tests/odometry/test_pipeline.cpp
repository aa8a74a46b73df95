// The pipeline's own rules (docs/method.md, steps 2, 5 and 6), each checked where it acts:
// with a scripted ScanMatcher (the registration's answers chosen by the test) the
// constant-velocity guess, the fallback to it, the plausibility check, the keyframe rule and
// the FIFO; with CFEAR's matcher the FIFO length of every preset and the motion compensation
// the pipeline applies to each scan.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <deque>
#include <functional>
#include <stdexcept>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/motion_compensation.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/run/lockstep.h"
#include "cfear/sim/simulated_sequence.h"

namespace {

using cfear::Se2;

// Answers match() with whatever `answer` says for each call, and records what it was given.
class ScriptedMatcher : public cfear::ScanMatcher {
 public:
  std::function<cfear::MatchResult(int call, const Se2& guess)> answer;
  std::vector<Se2> guesses, keyframe_poses;
  std::deque<Se2> fifo;

  std::string name() const override { return "scripted"; }
  bool usesSurfacePoints() const override { return false; }
  std::size_t keyframeCount() const override { return fifo.size(); }
  cfear::MatchResult match(const cfear::MatcherScan&, const Se2& guess) override {
    guesses.push_back(guess);
    return answer(static_cast<int>(guesses.size()), guess);
  }

 protected:
  void storeKeyframe(const cfear::MatcherScan&, const Se2& pose) override {
    keyframe_poses.push_back(pose);
    fifo.push_back(pose);
  }
  void dropOldestKeyframe() override { fifo.pop_front(); }
};

cfear::MatchResult converged(const Se2& pose) {
  cfear::MatchResult r;
  r.converged = true;
  r.reason = cfear::StopReason::kConverged;
  r.pose = pose;
  return r;
}
cfear::MatchResult failed() {
  cfear::MatchResult r;
  r.reason = cfear::StopReason::kTooFewCorrespondences;
  return r;
}

// Short simulated scans, 0.25 s apart (their content does not matter to a scripted matcher).
const cfear::sim::SimulatedSequence& scans() {
  static const cfear::sim::SimulatedSequence sim([] {
    cfear::sim::SimulationParams p;
    p.length_m = 100;
    p.max_scans = 12;
    return p;
  }());
  return sim;
}

struct PipelineRun {
  ScriptedMatcher* matcher;
  std::unique_ptr<cfear::RadarOdometry> odometry;
  std::vector<cfear::ScanReport> reports;
};
PipelineRun run(std::function<cfear::MatchResult(int, const Se2&)> answer, int max_keyframes = 10,
                std::size_t n = 12) {
  auto matcher = std::make_unique<ScriptedMatcher>();
  matcher->answer = std::move(answer);
  PipelineRun r{matcher.get(), nullptr, {}};
  cfear::OdometryConfig config = cfear::presetConfig("cfear-ctf-s10");
  config.max_keyframes = max_keyframes;
  r.odometry = std::make_unique<cfear::RadarOdometry>(config, std::move(matcher));
  for (std::size_t i = 0; i < n; ++i) r.reports.push_back(r.odometry->process(scans().read(i)));
  return r;
}

void expectPose(const Se2& a, const Se2& b, const std::string& what) {
  EXPECT_NEAR(a.x_m, b.x_m, 1e-12) << what;
  EXPECT_NEAR(a.y_m, b.y_m, 1e-12) << what;
  EXPECT_NEAR(a.yaw_rad, b.yaw_rad, 1e-12) << what;
}

// The scripted scans, counting how many were read.
class CountingSequence : public cfear::ScanSequence {
 public:
  CountingSequence() : ScanSequence(cfear::DatasetKind::kOxford, "counting") {
    for (std::size_t i = 0; i < scans().size(); ++i) entries_.push_back(scans().entry(i));
  }
  cfear::PolarScan read(std::size_t i) const override {
    ++reads;
    return scans().read(i);
  }
  mutable std::atomic<int> reads{0};
};

// Two pipelines in lockstep whose registrations throw at their 2nd and 4th match (scans 2
// and 4): each keeps its error, the other goes on, and once both have failed no further scan
// is decoded for nobody (beyond the decoder's window: 4 scans with one decode thread).
TEST(Lockstep, EachPipelineKeepsItsErrorAndTheRunEndsWhenNoneIsLeft) {
  const auto throwing_at = [](int failing_call) {
    auto matcher = std::make_unique<ScriptedMatcher>();
    matcher->answer = [failing_call](int call, const Se2& guess) {
      if (call == failing_call) throw std::runtime_error("scripted failure");
      return converged(guess);
    };
    return std::make_unique<cfear::RadarOdometry>(cfear::presetConfig("cfear-ctf-s10"),
                                                  std::move(matcher));
  };
  const auto a = throwing_at(2), b = throwing_at(4);
  cfear::LockstepRun run_a, run_b;
  run_a.odometry = a.get();
  run_b.odometry = b.get();
  const CountingSequence sequence;
  cfear::LockstepHooks one_decode_thread;
  one_decode_thread.decode_threads = 1;
  const std::size_t done = cfear::runLockstep(sequence, 12, {&run_a, &run_b}, one_decode_thread);
  EXPECT_EQ(done, 5u);                  // scans 0-4: b failed at scan 4
  EXPECT_LE(sequence.reads.load(), 9);  // and at most the window read ahead
  EXPECT_EQ(run_a.reports.size(), 2u);
  EXPECT_EQ(run_b.reports.size(), 4u);
  EXPECT_EQ(run_a.error, "stopped at scan 2: scripted failure");
  EXPECT_EQ(run_b.error, "stopped at scan 4: scripted failure");
}

// After one registered step the registration fails on every scan: each pose is then the
// previous one moved by the last velocity times the interval (eq. M14), the heading
// included, and it is what the next registration was given as its guess.
TEST(Pipeline, FallbackPoseIsThePreviousPoseMovedAtTheLastVelocity) {
  const Se2 step{1.2, 0.05, 0.03};
  const PipelineRun r =
      run([&](int call, const Se2&) { return call == 1 ? converged(step) : failed(); });
  Se2 expected = step;
  for (std::size_t i = 2; i < r.reports.size(); ++i) {
    expected = expected * step;  // scans are exactly 0.25 s apart: v * dt = step
    expectPose(r.reports[i].pose, expected, "scan " + std::to_string(i));
    expectPose(r.reports[i].guess, expected, "guess " + std::to_string(i));
    expectPose(r.matcher->guesses[i - 1], expected, "matcher's guess " + std::to_string(i));
    EXPECT_TRUE(r.reports[i].fallback);
  }
  expectPose(r.matcher->guesses[0], Se2{}, "the first guess: at rest");
}

// A registration that implies 200 m/s or more (here 100 m in a quarter second) is replaced by
// the guess; a degenerate one keeps its constrained pose.
TEST(Pipeline, ImplausibleResultsFallBackAndDegenerateOnesKeepTheirConstrainedPose) {
  const Se2 step{1.0, 0.0, 0.0};
  const Se2 constrained{2.9, 0.3, 0.01};
  const PipelineRun r = run(
      [&](int call, const Se2& guess) {
        if (call == 1) return converged(step);
        if (call == 2) return converged(guess * Se2{100, 0, 0});
        cfear::MatchResult m;
        m.reason = cfear::StopReason::kDegenerate;
        m.constrained_pose = constrained;
        return m;
      },
      10, 4);
  expectPose(r.reports[2].pose, r.reports[2].guess, "implausible: the guess");
  EXPECT_TRUE(r.reports[2].fallback);
  expectPose(r.reports[3].pose, constrained, "degenerate: the constrained pose");
  EXPECT_TRUE(r.reports[3].fallback);
  EXPECT_EQ(r.reports[3].reason, cfear::StopReason::kDegenerate);
}

// A degenerate scan that was slid along its weak direction and converged, but whose step is
// implausible, falls back to the guess: that guess must not become a keyframe (docs/method.md:
// "a fallback scan does not become a keyframe"), however far it is from the last one.
TEST(Pipeline, AnImplausibleDegenerateScanFallsBackAndIsNoKeyframe) {
  const PipelineRun r = run(
      [](int call, const Se2& guess) {
        if (call == 1) return converged(Se2{2.0, 0, 0});
        cfear::MatchResult slid = converged(guess * Se2{100, 0, 0});  // 400 m/s
        slid.reason = cfear::StopReason::kDegenerate;
        return slid;
      },
      10, 5);
  ASSERT_TRUE(r.reports[1].keyframe);
  for (std::size_t i = 2; i < 5; ++i) {
    EXPECT_TRUE(r.reports[i].fallback) << i;
    expectPose(r.reports[i].pose, r.reports[i].guess, "the guess");
    EXPECT_FALSE(r.reports[i].keyframe) << i << ": the guess, 2 m on, became a keyframe";
  }
  EXPECT_EQ(r.matcher->keyframe_poses.size(), 2u);
}

// Keyframes (step 6): the first scan, then every scan more than 1.5 m or 5 degrees from the
// last keyframe; a fallback scan never, a degenerate one may.
TEST(Pipeline, KeyframeRule) {
  const PipelineRun by_distance = run(
      [](int call, const Se2&) {
        return converged(Se2{1.0 * call, 0, 0});
      },
      10, 8);
  // Poses 0, 1, 2, ... m: keyframes at 0, 2, 4, 6 (1 m from the last is not enough, 2 m is).
  std::vector<bool> expected = {true, false, true, false, true, false, true, false};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(by_distance.reports[i].keyframe, expected[i]) << i;
  const PipelineRun by_angle = run(
      [](int call, const Se2&) {
        return converged(Se2{
            0, 0, call * cfear::radiansFromDegrees(3.0)});  // 3 degrees per scan, no translation
      },
      10, 6);
  expected = {true, false, true, false, true, false};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(by_angle.reports[i].keyframe, expected[i]) << i;
  const PipelineRun failing = run(
      [](int call, const Se2&) {
        return call == 1 ? converged(Se2{2, 0, 0}) : failed();
      },
      10, 6);
  for (std::size_t i = 2; i < 6; ++i) EXPECT_FALSE(failing.reports[i].keyframe) << i;
}

// The keyframe FIFO holds exactly max_keyframes: the oldest leaves when one more arrives.
TEST(Pipeline, KeyframeFifoHoldsMaxKeyframes) {
  const PipelineRun r = run(
      [](int call, const Se2&) {
        return converged(Se2{2.0 * call, 0, 0});
      },
      4, 12);
  ASSERT_EQ(r.matcher->keyframe_poses.size(), 12u);  // every scan is 2 m from the last
  EXPECT_EQ(r.matcher->keyframeCount(), 4u);
  EXPECT_EQ(r.odometry->matcher().keyframeCount(), 4u);
  EXPECT_EQ(r.matcher->fifo.front().x_m, 16.0);  // scans 8..11 remain
  EXPECT_EQ(r.matcher->fifo.back().x_m, 22.0);
}

// With CFEAR's matcher, every preset's FIFO ends as long as its published submap size.
class PresetFifo : public ::testing::TestWithParam<std::pair<const char*, std::size_t>> {};
TEST_P(PresetFifo, HoldsThePublishedNumberOfKeyframes) {
  cfear::sim::SimulationParams params;
  params.length_m = 300;
  params.max_scans = 60;
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(cfear::presetConfig(GetParam().first));
  for (std::size_t i = 0; i < sim.size(); ++i) odometry.process(sim.read(i));
  EXPECT_EQ(odometry.config().max_keyframes, static_cast<int>(GetParam().second));
  EXPECT_EQ(odometry.matcher().keyframeCount(), GetParam().second);
}
INSTANTIATE_TEST_SUITE_P(
    Presets, PresetFifo,
    ::testing::Values(std::make_pair("cfear-1", 1u), std::make_pair("cfear-2", 3u),
                      std::make_pair("cfear-3", 4u), std::make_pair("cfear-3-p2d", 4u),
                      std::make_pair("cfear-ctf", 4u), std::make_pair("cfear-ctf-s10", 10u)),
    [](const auto& info) {
      std::string name = info.param.first;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

// Step 2 as the pipeline applies it: each scan's points are compensated with the previous
// scan-to-scan motion, divided by its interval and multiplied by this scan's sweep.
TEST(Pipeline, CompensatesEachScanWithThePreviousMotionOverOneSweep) {
  cfear::sim::SimulationParams params;
  params.length_m = 300;
  params.max_scans = 40;
  const cfear::sim::SimulatedSequence sim(params);
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-3-p2d"));
  double largest_shift = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const cfear::PolarScan scan = sim.read(i);
    odometry.process(scan);
    if (i < 2) continue;
    const auto& t = odometry.trajectory();
    const Se2 motion =
        cfear::between(Se2::fromMatrix(t[i - 2].pose), Se2::fromMatrix(t[i - 1].pose));
    const double dt = 1e-6 * (t[i - 1].timestamp_us - t[i - 2].timestamp_us);
    cfear::RadarPoints expected;
    cfear::kStrongestPoints(scan, odometry.config().filter, expected);
    const cfear::RadarPoints raw = expected;
    cfear::compensateMotion(expected, motion.scaled(scan.sweepDuration_s() / dt),
                            scan.sweepDuration_s());
    const cfear::RadarPoints& got = odometry.lastScanPoints();
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t j = 0; j < got.size(); j += 37) {
      ASSERT_NEAR(got[j].x_m, expected[j].x_m, 1e-4) << "scan " << i << " point " << j;
      ASSERT_NEAR(got[j].y_m, expected[j].y_m, 1e-4) << "scan " << i << " point " << j;
      largest_shift = std::max(
          largest_shift,
          static_cast<double>(std::hypot(got[j].x_m - raw[j].x_m, got[j].y_m - raw[j].y_m)));
    }
  }
  EXPECT_GT(largest_shift, 0.5);  // the drive reaches speeds where compensation matters
}

TEST(Pipeline, RejectsNonIncreasingTimestampsAndAMissingMatcher) {
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-3-p2d"));
  const auto scan = scans().read(1);
  odometry.process(scan);
  EXPECT_THROW(odometry.process(scan), cfear::Error);
  EXPECT_THROW(cfear::RadarOdometry(cfear::presetConfig("cfear-3-p2d"), nullptr), cfear::Error);
}

}  // namespace

namespace {

// The confidence of each scan is the smaller of its own and the previous scan's (a step
// corrects what the previous pose got wrong); a fallback's own is 0; the first scan's is 1.
TEST(Pipeline, ConfidenceOfEachStepIsTheSmallerOfItsTwoScans) {
  const double own[] = {1.0, 1.0, 0.3, 1.0, 1.0, 0.8, 0.6, 1.0};
  const PipelineRun r = run(
      [&](int call, const Se2& guess) {
        if (call == 4) return failed();  // scan 4
        cfear::MatchResult m = converged(guess * Se2{1.0, 0, 0});
        m.confidence = own[call];
        return m;
      },
      10, 8);
  const double expected[] = {1.0, 1.0, 0.3, 0.3, 0.0, 0.0, 0.6, 0.6};
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_DOUBLE_EQ(r.reports[i].confidence, expected[i]) << "scan " << i;
  EXPECT_TRUE(r.reports[4].fallback);
  EXPECT_FALSE(r.reports[1].lowConfidence());
  EXPECT_TRUE(r.reports[2].lowConfidence());  // below 0.5
  EXPECT_FALSE(r.reports[6].lowConfidence());
  const auto spans = cfear::lowConfidenceSpans(r.reports);
  ASSERT_EQ(spans.size(), 1u);  // scans 2-5, 0.5-1.25 s after the first
  EXPECT_EQ(spans[0].scans, 4u);
  EXPECT_NEAR(spans[0].from_s, 0.5, 1e-9);
  EXPECT_NEAR(spans[0].to_s, 1.25, 1e-9);
  EXPECT_EQ(cfear::confidenceSummary(r.reports), "8 scans, 4 of them low confidence: 0.5-1.2 s");
  // Two runs of low scans with a confident one between are two spans, not one.
  std::vector<cfear::ScanReport> reports(7);
  const double confidence[] = {1.0, 0.2, 0.2, 0.9, 0.1, 1.0, 0.3};
  for (std::size_t i = 0; i < reports.size(); ++i) {
    reports[i].timestamp_us = 250000 * static_cast<std::int64_t>(i);
    reports[i].confidence = confidence[i];
  }
  const auto split = cfear::lowConfidenceSpans(reports);
  ASSERT_EQ(split.size(), 3u);
  EXPECT_EQ(split[0].scans, 2u);
  EXPECT_NEAR(split[1].from_s, 1.0, 1e-9);
  EXPECT_EQ(split[2].scans, 1u);
  EXPECT_EQ(cfear::confidenceSummary(reports),
            "7 scans, 4 of them low confidence: 0.2-0.5 s, 1.0 s, 1.5 s");
}

// After a weakly constrained scan the guess moves on at the mean velocity of the last four
// scans that were neither fallbacks nor placed along their weak direction by the guess (the
// weak scan's own step among them, so its error along the weak direction counts a quarter);
// after any other scan it is CFEAR's constant velocity.
TEST(Pipeline, AfterAWeakScanTheGuessUsesTheMeanOfTheLastFourSteps) {
  const double step_m[] = {0, 1.0, 1.2, 1.4, 1.6, 3.0, 1.5, 1.5};  // scan 5 weak
  Se2 last;
  const PipelineRun r = run(
      [&](int call, const Se2&) {
        last = last * Se2{step_m[call], 0, 0};
        cfear::MatchResult m = converged(last);
        m.weak = call == 5;
        return m;
      },
      10, 8);
  const auto& guesses = r.matcher->guesses;  // for scans 1..7
  ASSERT_EQ(guesses.size(), 7u);
  const auto guessed_step = [&](std::size_t scan) {
    return guesses[scan - 1].x_m - r.reports[scan - 1].pose.x_m;
  };
  EXPECT_NEAR(guessed_step(5), 1.6, 1e-9);                          // after scan 4: its step
  EXPECT_NEAR(guessed_step(6), (1.2 + 1.4 + 1.6 + 3.0) / 4, 1e-9);  // after the weak scan 5
  EXPECT_NEAR(guessed_step(7), 1.5, 1e-9);                          // after scan 6: its step
}

}  // namespace
