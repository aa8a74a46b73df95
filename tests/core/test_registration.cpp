// The registration core (docs/method.md, step 4) on problems whose answer is known: the loss
// and weight formulas, the coarse-to-fine schedule, the similarity-weighted optimum, outliers
// that only the Cauchy stage rejects, keyframe poses that must not change the answer (the P2D
// covariance rotated into the world), degenerate geometry, the outer convergence rules and the
// covariance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfear/angles.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/registration/convergence.h"
#include "cfear/registration/correspondence_weight.h"
#include "cfear/registration/covariance.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/registration_scratch.h"
#include "cfear/registration/robust_loss.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "cfear/registration/schedule.h"
#include "cfear/sim/simulated_sequence.h"
#include "simulated_features.h"

namespace {

using cfear::CostType;
using cfear::LossType;
using cfear::RegistrationParams;
using cfear::Se2;
using cfear::SurfaceFeature;

SurfaceFeature feature(const Eigen::Vector2d& mean, const Eigen::Vector2d& normal, int points,
                       double planarity,
                       const Eigen::Matrix2d& covariance = 0.05 * Eigen::Matrix2d::Identity()) {
  SurfaceFeature f;
  f.mean = mean;
  f.normal = normal.normalized();
  f.covariance = covariance;
  f.num_points = points;
  f.planarity = planarity;
  return f;
}

// Features on a circle of `radius` around the sensor, normals facing it: a layout that
// constrains every direction and whose weighted centroid is the origin.
std::vector<SurfaceFeature> ring(double radius, int count, double phase, int points,
                                 double planarity) {
  std::vector<SurfaceFeature> out;
  for (int i = 0; i < count; ++i) {
    const double a = phase + cfear::kTwoPi * i / count;
    const Eigen::Vector2d p(radius * std::cos(a), radius * std::sin(a));
    out.push_back(feature(p, -p, points, planarity));
  }
  return out;
}

// Registers `source` to one keyframe at `pose` holding `target`.
cfear::RegistrationResult registerTo(const std::vector<SurfaceFeature>& source,
                                     const std::vector<SurfaceFeature>& target, const Se2& pose,
                                     const Se2& guess, const RegistrationParams& params) {
  const cfear::Keyframe keyframe(target, pose, params.first_radius_m);
  return cfear::registerToKeyframes(source, {keyframe.view()}, guess, params);
}

TEST(RobustLoss, HuberAndCauchyKnownValues) {
  const cfear::RobustLoss huber{LossType::kHuber, 0.1}, cauchy{LossType::kCauchy, 0.1},
      none{LossType::kNone, 0.1};
  EXPECT_DOUBLE_EQ(huber.rho(0.004), 0.004);  // within a^2 = 0.01: quadratic
  EXPECT_DOUBLE_EQ(huber.rho(1.0), 2 * 0.1 * 1.0 - 0.01);
  EXPECT_DOUBLE_EQ(huber.weight(0.004), 1.0);
  EXPECT_DOUBLE_EQ(huber.weight(4.0), 0.1 / 2.0);
  EXPECT_DOUBLE_EQ(cauchy.rho(1.0), 0.01 * std::log(101.0));
  EXPECT_DOUBLE_EQ(cauchy.weight(1.0), 1.0 / 101.0);
  EXPECT_DOUBLE_EQ(none.rho(3.0), 3.0);
  EXPECT_DOUBLE_EQ(none.weight(3.0), 1.0);
  // Far out Cauchy gives up on a residual much more than Huber does.
  EXPECT_LT(cauchy.weight(1.44), 0.1 * huber.weight(1.44));
}

// Option 4: S(N_s, N_t) + max(n_s . n_t, 0) + S(p_s, p_t), S(a, b) = 2 min / sum.
TEST(SimilarityWeight, KnownValues) {
  EXPECT_DOUBLE_EQ(cfear::similarity(10, 30), 0.5);
  EXPECT_DOUBLE_EQ(cfear::similarity(7, 7), 1.0);
  EXPECT_DOUBLE_EQ(cfear::similarity(0, 0), 0.0);
  const SurfaceFeature a = feature({1, 0}, {1, 0}, 10, 1.0), b = feature({1, 0}, {1, 0}, 30, 3.0);
  EXPECT_DOUBLE_EQ(cfear::similarityWeight(a, b, 0.8), 0.5 + 0.8 + 0.5);
  EXPECT_DOUBLE_EQ(cfear::similarityWeight(a, a, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(cfear::similarityWeight(a, b, -0.5), 1.0);  // opposing normals add nothing
}

// Coarse-to-fine: Huber at 4 m, Huber at 2 m, then Cauchy at 1.5 m; at least 3 outer
// iterations. Without it: the configured loss throughout, 4 m then 2 m.
TEST(Schedule, CoarseToFineStages) {
  RegistrationParams ctf;
  ctf.coarse_to_fine = true;
  ctf.loss = LossType::kNone;  // ignored by the schedule
  const cfear::OuterStage expected[] = {{LossType::kHuber, 4.0},
                                        {LossType::kHuber, 2.0},
                                        {LossType::kCauchy, 1.5},
                                        {LossType::kCauchy, 1.5},
                                        {LossType::kCauchy, 1.5}};
  for (int outer = 0; outer < 5; ++outer) {
    EXPECT_EQ(cfear::outerStage(outer, ctf).loss, expected[outer].loss) << "outer " << outer;
    EXPECT_EQ(cfear::outerStage(outer, ctf).radius_m, expected[outer].radius_m)
        << "outer " << outer;
  }
  EXPECT_EQ(cfear::minOuterIterations(ctf), 3);
  RegistrationParams plain;
  plain.loss = LossType::kCauchy;
  EXPECT_EQ(cfear::outerStage(0, plain).loss, LossType::kCauchy);
  EXPECT_EQ(cfear::outerStage(0, plain).radius_m, 4.0);
  EXPECT_EQ(cfear::outerStage(5, plain).loss, LossType::kCauchy);
  EXPECT_EQ(cfear::outerStage(5, plain).radius_m, 2.0);
  EXPECT_EQ(cfear::minOuterIterations(plain), 2);
}

// Two rings of correspondences, each centred on the sensor, displaced by different offsets:
// the inner pairs alike (weight 3), the outer ones unlike in point count and planarity
// (weight 2). With P2P and no robust loss the optimum is the weighted mean offset, (3 d_A +
// 2 d_B) / 5 = (0.1, 0.12); uniform weights give the plain mean, (0, 0.15).
TEST(Registration, SimilarityWeightsGiveTheWeightedOptimum) {
  const Eigen::Vector2d d_a(0.5, 0.0), d_b(-0.5, 0.3);
  std::vector<SurfaceFeature> source, target;
  for (auto f : ring(10, 8, 0.0, 20, 2.0)) {
    source.push_back(f);
    f.mean += d_a;
    target.push_back(f);
  }
  for (auto f : ring(25, 8, cfear::kPi / 8, 10, 1.0)) {
    source.push_back(f);
    f.mean += d_b;
    f.num_points = 30;
    f.planarity = 3.0;
    target.push_back(f);
  }
  RegistrationParams params;
  params.cost = CostType::kP2P;
  params.loss = LossType::kNone;
  params.relative_cost_epsilon = 1e-12;
  const auto weighted = registerTo(source, target, Se2{}, Se2{}, params);
  ASSERT_TRUE(weighted.converged) << cfear::stopReasonName(weighted.reason);
  EXPECT_NEAR(weighted.pose.x_m, 0.10, 1e-6);
  EXPECT_NEAR(weighted.pose.y_m, 0.12, 1e-6);
  EXPECT_NEAR(weighted.pose.yaw_rad, 0.0, 1e-8);
  params.similarity_weights = false;
  const auto uniform = registerTo(source, target, Se2{}, Se2{}, params);
  ASSERT_TRUE(uniform.converged);
  EXPECT_NEAR(uniform.pose.x_m, 0.0, 1e-6);
  EXPECT_NEAR(uniform.pose.y_m, 0.15, 1e-6);
}

// 24 correspondences that agree on the identity and 8 outliers (a passing car) 1.2 m off,
// close enough to stay associated at every radius. Huber (a = 0.1) still gives each outlier a
// constant pull, a bias of 8 a / 24 = 3.3 cm; Cauchy (c = 0.1) a pull that fades as 1 / r,
// 8 (1.2 / 145) / 24 = 0.28 cm. The coarse-to-fine schedule must end with Cauchy's answer.
TEST(Registration, CauchyStageRejectsOutliersThatHuberDoesNot) {
  std::vector<SurfaceFeature> source, target;
  for (const auto& f : ring(12, 12, 0.0, 15, 2.0)) source.push_back(f), target.push_back(f);
  for (const auto& f : ring(20, 12, 0.2, 15, 2.0)) source.push_back(f), target.push_back(f);
  // Outliers on both sides, so that no rotation can explain them.
  for (int i = 0; i < 8; ++i) {
    const double side = i < 4 ? 1.0 : -1.0;
    auto f = feature({side * 28.0, -4.5 + 3.0 * (i % 4)}, {-side, 0.1}, 15, 2.0);
    source.push_back(f);
    f.mean.x() += 1.2;
    target.push_back(f);
  }
  RegistrationParams huber;
  huber.cost = CostType::kP2P;
  huber.loss = LossType::kHuber;
  const auto biased = registerTo(source, target, Se2{}, Se2{}, huber);
  RegistrationParams ctf = huber;
  ctf.coarse_to_fine = true;
  const auto robust = registerTo(source, target, Se2{}, Se2{}, ctf);
  ASSERT_TRUE(biased.converged && robust.converged);
  const double huber_error = std::hypot(biased.pose.x_m, biased.pose.y_m);
  const double ctf_error = std::hypot(robust.pose.x_m, robust.pose.y_m);
  std::printf(
      "outlier bias: Huber %.4f m (yaw %.2e), coarse-to-fine (Cauchy last) %.4f m (yaw "
      "%.2e, %d outer iterations)\n",
      huber_error, biased.pose.yaw_rad, ctf_error, robust.pose.yaw_rad, robust.outer_iterations);
  EXPECT_GT(huber_error, 0.02);              // Huber is pulled by the outliers (measured 3.3 cm)
  EXPECT_LT(ctf_error, 0.25 * huber_error);  // ... the Cauchy stage mostly not
  EXPECT_LT(ctf_error, 0.0035);              // measured 0.28 cm
}

// Surface points of two consecutive simulated urban scans (real anisotropic covariances).
struct ScanPair {
  std::vector<SurfaceFeature> target, source;
  Se2 motion;  // true T_target_source
};
ScanPair simulatedPair() {
  cfear::sim::SimulationParams params;
  params.length_m = 300;
  params.max_scans = 32;
  const cfear::sim::SimulatedSequence sim(params);
  ScanPair pair;
  pair.target = cfear::test::surfacePointsOf(sim, 30);
  pair.source = cfear::test::surfacePointsOf(sim, 31);
  const auto& gt = *sim.groundTruth();
  pair.motion = Se2::fromMatrix(cfear::rigidInverse(gt[30].pose) * gt[31].pose);
  return pair;
}

// The same problem posed in another world frame: the keyframe placed at P (a large yaw), the
// guess moved by P too, must give P times the answer at the identity. P2D's information
// matrix uses the keyframe covariances rotated into the world, R_k C R_k^T (eq. M6); left in
// the keyframe's frame, the answers part.
TEST(Registration, KeyframePoseDoesNotChangeTheAnswer) {
  const ScanPair pair = simulatedPair();
  for (const bool ctf : {false, true}) {
    RegistrationParams params;
    params.coarse_to_fine = ctf;
    const Se2 guess = pair.motion * Se2{0.3, -0.2, 0.02};
    const auto at_identity = registerTo(pair.source, pair.target, Se2{}, guess, params);
    ASSERT_TRUE(at_identity.converged);
    for (const Se2& P : {Se2{50, -20, 1.75}, Se2{-300, 800, -2.6}}) {
      const auto moved = registerTo(pair.source, pair.target, P, P * guess, params);
      ASSERT_TRUE(moved.converged);
      const Se2 back = cfear::between(P, moved.pose);
      EXPECT_NEAR(back.x_m, at_identity.pose.x_m, 1e-5) << "ctf " << ctf << " yaw " << P.yaw_rad;
      EXPECT_NEAR(back.y_m, at_identity.pose.y_m, 1e-5) << "ctf " << ctf << " yaw " << P.yaw_rad;
      EXPECT_NEAR(back.yaw_rad, at_identity.pose.yaw_rad, 1e-6) << "ctf " << ctf;
    }
    // And the answer is the true motion, to a few centimetres.
    EXPECT_LT(
        std::hypot(at_identity.pose.x_m - pair.motion.x_m, at_identity.pose.y_m - pair.motion.y_m),
        0.05);
  }
}

// The odometry's keyframes keep their world-frame targets (computed once) and are recycled
// when they leave the FIFO: the registration must give the same bits as with targets
// computed at every call, for P2D (information matrices) and P2L, at a keyframe pose that
// rotates the covariances, and after a keyframe was rebuilt from other features.
TEST(Registration, CachedTargetsAndRecycledKeyframesGiveTheSameBits) {
  const ScanPair pair = simulatedPair();
  for (const CostType cost : {CostType::kP2D, CostType::kP2L}) {
    RegistrationParams params;
    params.cost = cost;
    const Se2 P{50, -20, 1.75};
    const Se2 guess = P * pair.motion * Se2{0.3, -0.2, 0.02};
    const cfear::Keyframe per_call(pair.target, P, params.first_radius_m);
    ASSERT_EQ(per_call.view().targets, nullptr);
    const auto expected = cfear::registerToKeyframes(pair.source, {per_call.view()}, guess, params);
    ASSERT_TRUE(expected.converged);

    cfear::Keyframe cached(pair.source, Se2{3, 4, -0.5}, params);  // other features first
    cached.rebuild(pair.target, P, params);
    ASSERT_NE(cached.view().targets, nullptr);
    ASSERT_EQ(cached.view().targets->size(), pair.target.size());
    cfear::RegistrationScratch scratch;
    for (int run = 0; run < 2; ++run) {  // the second run reuses the scratch's buffers
      const auto got =
          cfear::registerToKeyframes(pair.source, {cached.view()}, guess, params, scratch);
      EXPECT_EQ(got.pose.x_m, expected.pose.x_m);
      EXPECT_EQ(got.pose.y_m, expected.pose.y_m);
      EXPECT_EQ(got.pose.yaw_rad, expected.pose.yaw_rad);
      EXPECT_EQ(got.cost, expected.cost);
      EXPECT_EQ(got.correspondences, expected.correspondences);
      EXPECT_EQ(got.inner_iterations, expected.inner_iterations);
      EXPECT_TRUE(got.covariance == expected.covariance);
    }
  }
}

// A tunnel: two walls along x, every normal across them. Along x nothing is observable; the
// registration must say so, and its constrained pose must keep the guess along the tunnel and
// the estimate across it (the true cross-track offset 0.2 m) and in heading.
TEST(Registration, DegenerateTunnelKeepsTheGuessAlongTheTunnel) {
  std::vector<SurfaceFeature> target, source;
  for (int i = -10; i <= 10; ++i)
    for (const double wall : {-5.0, 5.0}) {
      const auto f = feature({2.0 * i, wall}, {0, -wall}, 15, 4.0);
      target.push_back(f);
      auto s = f;
      s.mean = f.mean - Eigen::Vector2d(1.0, 0.2);  // the sensor moved 1.0 m along, 0.2 across
      source.push_back(s);
    }
  RegistrationParams params;
  params.cost = CostType::kP2L;
  const Se2 guess{0.6, 0.0, 0.0};
  const auto r = registerTo(source, target, Se2{}, guess, params);
  EXPECT_EQ(r.reason, cfear::StopReason::kDegenerate) << cfear::stopReasonName(r.reason);
  EXPECT_FALSE(r.converged);
  EXPECT_LT(r.normal_spread, params.min_normal_spread);
  EXPECT_EQ(r.pose.x_m, guess.x_m);  // not converged: the result is the guess
  EXPECT_NEAR(r.constrained_pose.x_m, 0.6, 1e-6);
  EXPECT_NEAR(r.constrained_pose.y_m, 0.2, 1e-3);
  EXPECT_NEAR(r.constrained_pose.yaw_rad, 0.0, 1e-4);
}

TEST(Registration, BadInputIsReported) {
  const auto rings = ring(10, 8, 0, 10, 1);
  RegistrationParams params;
  EXPECT_EQ(cfear::registerToKeyframes(rings, {}, Se2{}, params).reason,
            cfear::StopReason::kInvalidInput);
  EXPECT_EQ(registerTo(rings, rings, Se2{}, Se2{NAN, 0, 0}, params).reason,
            cfear::StopReason::kInvalidInput);
  const auto few =
      registerTo(ring(10, 4, 0, 10, 1), ring(10, 4, 0, 10, 1), Se2{}, Se2{0.1, 0, 0}, params);
  EXPECT_EQ(few.reason, cfear::StopReason::kTooFewCorrespondences);  // 4 < 10
  EXPECT_EQ(few.pose.x_m, 0.1);
}

// Outer convergence (eq. M11): judged only between iterations at the same stage, after the
// minimum number; a rising mean cost undoes the last iteration.
TEST(OuterConvergence, Rules) {
  RegistrationParams params;  // min 2 outer iterations, relative epsilon 1e-5
  const cfear::OuterStage coarse{LossType::kHuber, 4.0}, mid{LossType::kHuber, 2.0};
  const Eigen::Vector3d a(0, 0, 0), b(0.5, 0, 0);
  using Verdict = cfear::OuterConvergence::Verdict;
  cfear::OuterConvergence c(params);
  EXPECT_EQ(c.after(0, coarse, 1.0, a, b), Verdict::kContinue);  // nothing to compare with
  EXPECT_EQ(c.after(1, mid, 1.0, a, b), Verdict::kContinue);     // another stage
  EXPECT_EQ(c.after(2, mid, 0.5, a, b), Verdict::kContinue);     // still improving, moving
  EXPECT_EQ(c.after(3, mid, 0.5 * (1 - 1e-7), a, b), Verdict::kConverged);
  cfear::OuterConvergence d(params);
  d.after(0, mid, 1.0, a, b);
  EXPECT_EQ(d.after(1, mid, 1.1, a, b), Verdict::kRevert);
  cfear::OuterConvergence e(params);
  e.after(0, mid, 1.0, a, b);
  EXPECT_EQ(e.after(1, mid, 0.5, a, a + Eigen::Vector3d(5e-5, 0, 5e-6)), Verdict::kConverged);
}

// Cov(x) = H^-1 * 2 f / (n - 3) (eq. M12).
TEST(PoseCovariance, InverseHessianTimesResidualVariance) {
  const Eigen::Matrix3d H = Eigen::Vector3d(4, 1, 2).asDiagonal();
  const Eigen::Matrix3d cov = cfear::poseCovariance(H, 3.0, 13);  // 2 * 3 / 10 = 0.6
  EXPECT_DOUBLE_EQ(cov(0, 0), 0.6 / 4);
  EXPECT_DOUBLE_EQ(cov(1, 1), 0.6);
  EXPECT_DOUBLE_EQ(cov(2, 2), 0.3);
  EXPECT_DOUBLE_EQ(cov(0, 1), 0.0);
  EXPECT_TRUE(std::isinf(cfear::poseCovariance(Eigen::Matrix3d::Zero(), 1, 20)(0, 0)));
}

}  // namespace
