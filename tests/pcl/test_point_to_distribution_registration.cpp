// PointToDistributionRegistration on the real Oxford scans: exact recovery of known
// transforms for every cost and loss, the ground-truth motion of the 10 real scan pairs,
// the pcl::Registration conventions, multiple keyframes, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "cfear/angles.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/point_to_distribution_registration.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/pcl/surface_cloud.h"
#include "cfear/sim/simulated_sequence.h"
#include "oxford_clouds.h"

namespace {

using Surface = pcl::PointCloud<cfear::PointSurface>;
using Registration =
    cfear::PointToDistributionRegistration<cfear::PointSurface, cfear::PointSurface>;

Eigen::Matrix4f planar(double x, double y, double yaw_deg) {
  return cfear::Se2{x, y, cfear::radiansFromDegrees(yaw_deg)}.matrix().cast<float>();
}

Surface::Ptr moved(const Surface& in, const Eigen::Matrix4f& T) {
  Surface::Ptr out(new Surface);
  cfear::transformSurfaceCloud(in, *out, T);
  return out;
}

double yawDeg(const Eigen::Matrix4f& T) {
  return std::atan2(T(1, 0), T(0, 0)) * 180.0 / cfear::kPi;
}

class RealOxford : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (cfear::test::haveData("oxford_tiny")) scans_ = new cfear::test::OxfordScans;
  }
  static void TearDownTestSuite() {
    delete scans_;
    scans_ = nullptr;
  }
  void SetUp() override { CFEAR_REQUIRE_DATA("oxford_tiny"); }
  static cfear::test::OxfordScans* scans_;
};
cfear::test::OxfordScans* RealOxford::scans_ = nullptr;

struct Config {
  const char* name;
  cfear::CostType cost;
  cfear::LossType loss;
  bool ctf;
};

// Every scan's surface points registered, through the pcl::Registration interface from an
// identity guess, to a copy moved by known transforms up to 2 m and 5 degrees: every cost and
// loss recovers them to 1 cm and 0.05 degrees. (An exact copy has an exact answer for every
// cost: what tells the costs, losses and weights apart is in tests/core/test_registration.)
class ExactCopy : public RealOxford, public ::testing::WithParamInterface<Config> {};

TEST_P(ExactCopy, RecoversKnownTransforms) {
  const Config& c = GetParam();
  const Eigen::Matrix4f transforms[] = {planar(2.0, 0.0, 0.0), planar(0.0, -1.5, 3.0),
                                        planar(1.2, 1.2, -5.0), planar(-2.0, 0.5, 5.0)};
  double worst_t = 0, worst_r = 0;
  for (std::size_t s = 0; s < scans_->scans.size(); ++s) {
    const auto source = cfear::test::surfaceCloud(*scans_, s);
    for (const auto& T : transforms) {
      const auto target = moved(*source, T);
      Registration reg;
      cfear::RegistrationParams p;
      p.cost = c.cost;
      p.loss = c.loss;
      p.coarse_to_fine = c.ctf;
      reg.setRegistrationParams(p);
      reg.setInputSource(source);
      reg.setInputTarget(target);
      Surface aligned;
      reg.align(aligned);
      ASSERT_TRUE(reg.hasConverged())
          << "scan " << s << ": " << cfear::stopReasonName(reg.getStopReason());
      const Eigen::Matrix4f E = reg.getFinalTransformation();
      const double dt = (E.topRightCorner<2, 1>() - T.topRightCorner<2, 1>()).norm();
      const double dr = std::abs(yawDeg(E) - yawDeg(T));
      worst_t = std::max(worst_t, dt);
      worst_r = std::max(worst_r, dr);
      EXPECT_LT(dt, 0.01) << "scan " << s;
      EXPECT_LT(dr, 0.05) << "scan " << s;
    }
  }
  std::printf("%s: worst error over 11 scans x 4 transforms: %.5f m, %.5f deg\n", c.name, worst_t,
              worst_r);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCostAndLoss, ExactCopy,
    ::testing::Values(Config{"p2p_none", cfear::CostType::kP2P, cfear::LossType::kNone, false},
                      Config{"p2p_huber", cfear::CostType::kP2P, cfear::LossType::kHuber, false},
                      Config{"p2p_cauchy", cfear::CostType::kP2P, cfear::LossType::kCauchy, false},
                      Config{"p2l_none", cfear::CostType::kP2L, cfear::LossType::kNone, false},
                      Config{"p2l_huber", cfear::CostType::kP2L, cfear::LossType::kHuber, false},
                      Config{"p2l_cauchy", cfear::CostType::kP2L, cfear::LossType::kCauchy, false},
                      Config{"p2d_none", cfear::CostType::kP2D, cfear::LossType::kNone, false},
                      Config{"p2d_huber", cfear::CostType::kP2D, cfear::LossType::kHuber, false},
                      Config{"p2d_cauchy", cfear::CostType::kP2D, cfear::LossType::kCauchy, false},
                      Config{"p2d_ctf", cfear::CostType::kP2D, cfear::LossType::kHuber, true}),
    [](const auto& info) { return std::string(info.param.name); });

// Scan i registered to scan i-1 with the CFEAR-3 P2D settings (k = 12, z_min = 60, r = 3,
// P2D, Huber 0.1, intensity weights, lambda 0.1), motion-compensated with the previous
// estimate and started from it (constant velocity), against the real ground truth.
TEST_F(RealOxford, TenRealPairsMatchTheGroundTruth) {
  cfear::Se2 motion{0, 0, 0};  // the first pair starts from standstill
  double sum_t = 0, sum_r = 0;
  std::printf("pair | est x y yaw(deg) | gt x y yaw(deg) | error m deg\n");
  for (std::size_t i = 1; i < scans_->scans.size(); ++i) {
    const auto target = cfear::test::surfaceCloud(*scans_, i - 1, &motion);
    const auto source = cfear::test::surfaceCloud(*scans_, i, &motion);
    Registration reg;
    reg.setInputSource(source);
    reg.setInputTarget(target);
    Surface aligned;
    reg.align(aligned, cfear::Se2{motion.x_m, motion.y_m, motion.yaw_rad}.matrix().cast<float>());
    ASSERT_TRUE(reg.hasConverged())
        << "pair " << i << ": " << cfear::stopReasonName(reg.getStopReason());
    const cfear::Se2 est = cfear::Se2::fromMatrix(reg.getFinalTransformation().cast<double>());
    const cfear::Se2 gt = scans_->groundTruthMotion(i);
    const double et = std::hypot(est.x_m - gt.x_m, est.y_m - gt.y_m);
    const double er = cfear::degreesFromRadians(std::abs(est.yaw_rad - gt.yaw_rad));
    std::printf("%4zu | %.3f %.3f %.3f | %.3f %.3f %.3f | %.3f %.3f | spread %.2f\n", i, est.x_m,
                est.y_m, cfear::degreesFromRadians(est.yaw_rad), gt.x_m, gt.y_m,
                cfear::degreesFromRadians(gt.yaw_rad), et, er, reg.getResult().normal_spread);
    sum_t += et;
    sum_r += er;
    motion = est;
  }
  std::printf(
      "mean error per pair: %.3f m, %.3f deg (authors' code, 4 keyframes: 0.090 m, 0.107 deg)\n",
      sum_t / 10, sum_r / 10);
  // Measured at commit: 0.080 m / 0.098 deg; bounds 25 % above.
  EXPECT_LT(sum_t / 10, 0.100);
  EXPECT_LT(sum_r / 10, 0.123);
}

TEST_F(RealOxford, PlainCloudsAndPclConventions) {
  // pcl::PointXYZI in, exactly as an ICP user would call it.
  const auto radar = cfear::test::pointCloud(*scans_, 3);
  pcl::PointCloud<pcl::PointXYZI>::Ptr source(new pcl::PointCloud<pcl::PointXYZI>),
      target(new pcl::PointCloud<pcl::PointXYZI>);
  for (const auto& p : *radar) {
    pcl::PointXYZI q;
    q.x = p.x, q.y = p.y, q.z = 0, q.intensity = p.intensity;
    source->push_back(q);
  }
  const Eigen::Matrix4f T = planar(1.0, -0.5, 2.0);
  pcl::transformPointCloud(*source, *target, T);
  cfear::PointToDistributionRegistration<pcl::PointXYZI, pcl::PointXYZI> reg;
  reg.setInputSource(source);
  reg.setInputTarget(target);
  reg.setMaximumIterations(6);
  int callbacks = 0;
  std::function<void(const pcl::PointCloud<pcl::PointXYZI>&, const pcl::Indices&,
                     const pcl::PointCloud<pcl::PointXYZI>&, const pcl::Indices&)>
      cb = [&](const auto&, const auto&, const auto&, const auto&) { ++callbacks; };
  reg.registerVisualizationCallback(cb);
  // A 3-D guess: z, roll and pitch are carried through untouched.
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  guess.topLeftCorner<3, 3>() =
      Eigen::AngleAxisf(0.01f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  guess(2, 3) = 1.25f;
  pcl::PointCloud<pcl::PointXYZI> aligned;
  reg.align(aligned, guess);
  ASSERT_TRUE(reg.hasConverged()) << cfear::stopReasonName(reg.getStopReason());
  const Eigen::Matrix4f E = reg.getFinalTransformation();
  EXPECT_NEAR(E(0, 3), 1.0, 0.01);
  EXPECT_NEAR(E(1, 3), -0.5, 0.01);
  EXPECT_NEAR(E(2, 3), 1.25, 1e-6);
  EXPECT_NEAR(std::atan2(E(2, 1), E(2, 2)), 0.01, 1e-4);  // roll kept
  EXPECT_LE(reg.getResult().outer_iterations, 6);
  EXPECT_GE(callbacks, 2);  // once at registration, then once per outer iteration
  EXPECT_EQ(aligned.size(), source->size());
  // Output = source moved by the result.
  EXPECT_NEAR(aligned[10].x, (E * (*source)[10].getVector4fMap())(0), 1e-4);
  EXPECT_GT(reg.getCovariance()(0, 0), 0.0);
  // getFitnessScore works as in PCL (here every point is 1.25 m above its twin), and its
  // k-d tree is built only when it is called.
  EXPECT_FALSE(reg.isFitnessTreeBuilt());
  EXPECT_GT(reg.getFitnessScore(), 1.25 * 1.25);  // and a little more: the roll tilts far points
  EXPECT_TRUE(reg.isFitnessTreeBuilt());
  reg.align(aligned);
  EXPECT_LT(reg.getFitnessScore(), 0.01);
}

// The class's state as a PCL user drives it: after a good align(), an empty target (or
// source) must not leave the previous cloud in place (pcl::Registration keeps it and the
// next align() registered to it, "converged"); clearKeyframes() must not print PCL errors;
// non-finite points are skipped, not a reason to refuse the cloud.
TEST_F(RealOxford, EveryOrderOfSetAlignAndClearAnswersForTheCloudsItHolds) {
  const auto source = cfear::test::surfaceCloud(*scans_, 2);
  const Eigen::Matrix4f T = planar(1.5, -0.5, 2.0);
  const auto target = moved(*source, T);
  const Surface::Ptr empty(new Surface);
  Registration reg;
  Surface aligned;
  const auto alignedNear = [&](const Eigen::Matrix4f& want,
                               const Eigen::Matrix4f& guess = Eigen::Matrix4f::Identity()) {
    reg.align(aligned, guess);
    return reg.hasConverged() &&
           (reg.getFinalTransformation().topRightCorner<2, 1>() - want.topRightCorner<2, 1>())
                   .norm() < 0.01;
  };
  reg.setInputSource(source);
  reg.setInputTarget(target);
  ASSERT_TRUE(alignedNear(T));
  testing::internal::CaptureStderr();
  reg.setInputTarget(empty);
  reg.align(aligned);
  EXPECT_FALSE(reg.hasConverged());
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kInvalidInput);
  reg.setInputTarget(target);
  EXPECT_TRUE(alignedNear(T));
  reg.setInputSource(empty);
  reg.align(aligned);
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kInvalidInput);
  reg.setInputSource(source);
  EXPECT_TRUE(alignedNear(T));
  // Keyframes, then cleared: nothing to register to, and no PCL error on the way.
  reg.addKeyframe(target, Eigen::Matrix4f::Identity());
  EXPECT_TRUE(alignedNear(T));
  reg.clearKeyframes();
  reg.align(aligned);
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kInvalidInput);
  reg.addKeyframe(target, planar(10, 0, 0));
  EXPECT_TRUE(alignedNear(planar(10, 0, 0) * T, planar(10, 0, 0)));
  reg.removeOldestKeyframe();
  reg.align(aligned);
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kInvalidInput);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("ERROR"), std::string::npos) << printed;
  // One NaN point in either cloud: the same answer as without it, bit for bit.
  Registration clean, dirty;
  clean.setInputSource(source);
  clean.setInputTarget(target);
  clean.align(aligned);
  Surface::Ptr nan_source(new Surface(*source)), nan_target(new Surface(*target));
  nan_source->push_back((*source)[0]);
  nan_source->back().x = NAN;
  nan_source->is_dense = false;
  nan_target->insert(nan_target->begin() + 5, (*target)[5]);
  (*nan_target)[5].cov[1] = std::numeric_limits<float>::infinity();
  nan_target->is_dense = false;
  dirty.setInputSource(nan_source);
  dirty.setInputTarget(nan_target);
  dirty.align(aligned);
  ASSERT_TRUE(dirty.hasConverged()) << cfear::stopReasonName(dirty.getStopReason());
  EXPECT_TRUE(dirty.getFinalTransformation() == clean.getFinalTransformation());
  EXPECT_EQ(dirty.getResult().correspondences, clean.getResult().correspondences);
}

TEST_F(RealOxford, SeveralKeyframesAtFixedPoses) {
  // Three keyframes: scans 0, 1, 2 placed at their ground-truth poses; scan 3 must come out
  // at its ground-truth pose, in the world frame.
  const auto& gt = *scans_->sequence->groundTruth();
  Registration reg;
  cfear::RegistrationParams p;
  p.coarse_to_fine = true;
  reg.setRegistrationParams(p);
  for (int k = 0; k < 3; ++k)
    reg.addKeyframe(cfear::test::surfaceCloud(*scans_, k), gt[k].pose.cast<float>());
  EXPECT_EQ(reg.getNumberOfKeyframes(), 3u);
  reg.setInputSource(cfear::test::surfaceCloud(*scans_, 3));
  const Eigen::Matrix4f guess =
      (gt[2].pose * cfear::rigidInverse(gt[1].pose) * gt[2].pose).cast<float>();
  Surface aligned;
  reg.align(aligned, guess);
  ASSERT_TRUE(reg.hasConverged()) << cfear::stopReasonName(reg.getStopReason());
  const cfear::Se2 est = cfear::Se2::fromMatrix(reg.getFinalTransformation().cast<double>());
  const cfear::Se2 want = cfear::Se2::fromMatrix(gt[3].pose);
  const double error_m = std::hypot(est.x_m - want.x_m, est.y_m - want.y_m);
  const double error_deg = cfear::degreesFromRadians(std::abs(est.yaw_rad - want.yaw_rad));
  std::printf("scan 3 against 3 keyframes: %.4f m, %.4f deg off the ground truth\n", error_m,
              error_deg);
  EXPECT_LT(error_m, 0.079);    // measured 0.063 m
  EXPECT_LT(error_deg, 0.132);  // measured 0.105 deg
  // Matched in several keyframes: more correspondences than source features.
  EXPECT_GT(reg.getResult().correspondences, 1.5 * reg.getSourceFeatures().size());
}

TEST_F(RealOxford, HashGridAndKdTreeGiveTheSameResult) {
  const auto source = cfear::test::surfaceCloud(*scans_, 5);
  const auto target = moved(*source, planar(1.5, 0.7, -3.0));
  Eigen::Matrix4f results[2];
  for (int i = 0; i < 2; ++i) {
    Registration reg;
    reg.setNeighbourSearch(i == 0 ? Registration::NeighbourSearch::kHashGrid
                                  : Registration::NeighbourSearch::kKdTree);
    reg.setInputSource(source);
    reg.setInputTarget(target);
    Surface aligned;
    reg.align(aligned);
    ASSERT_TRUE(reg.hasConverged());
    results[i] = reg.getFinalTransformation();
  }
  EXPECT_TRUE(results[0].isApprox(results[1], 1e-6f));
}

TEST(RegistrationBadInput, ReportsInsteadOfThrowing) {
  Surface::Ptr empty(new Surface), few(new Surface), nan(new Surface);
  cfear::PointSurface p;
  p.x = 1, p.y = 2, p.z = 0, p.normal_x = 1, p.normal_y = 0, p.normal_z = 0;
  p.cov[0] = 0.1f, p.cov[1] = 0, p.cov[2] = 0, p.cov[3] = 0.01f;
  p.num_points = 10, p.planarity = 1, p.intensity = 90;
  for (int i = 0; i < 4; ++i) {
    p.y = 2.0f + i;
    few->push_back(p);
  }
  *nan = *few;
  (*nan)[2].x = NAN;
  const Eigen::Matrix4f guess = planar(0.3, 0.2, 1.0);
  auto run = [&](const Surface::Ptr& src, const Surface::Ptr& tgt) {
    Registration reg;
    reg.setInputSource(src);
    reg.setInputTarget(tgt);
    Surface aligned;
    EXPECT_NO_THROW(reg.align(aligned, guess));
    EXPECT_FALSE(reg.hasConverged());
    EXPECT_TRUE(reg.getFinalTransformation().isApprox(guess));
    return reg.getStopReason();
  };
  EXPECT_EQ(run(empty, few), cfear::StopReason::kInvalidInput);
  EXPECT_EQ(run(few, empty), cfear::StopReason::kInvalidInput);
  // A NaN point is skipped (as PCL's registrations skip them in clouds that are not dense):
  // three finite points are left, too few; a cloud of NaN points alone is invalid input.
  EXPECT_EQ(run(nan, few), cfear::StopReason::kTooFewCorrespondences);
  EXPECT_EQ(run(few, nan), cfear::StopReason::kTooFewCorrespondences);
  Surface::Ptr all_nan(new Surface(*nan));
  for (auto& q : *all_nan) q.y = NAN;
  EXPECT_EQ(run(all_nan, few), cfear::StopReason::kInvalidInput);
  EXPECT_EQ(run(few, all_nan), cfear::StopReason::kInvalidInput);
  EXPECT_EQ(run(few, few), cfear::StopReason::kTooFewCorrespondences);  // 4 < 10
}

// A straight tunnel: along the track nothing constrains the motion. The registration must
// say so and keep the guess.
TEST(RegistrationBadInput, CorridorIsDegenerate) {
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::Scene::kCorridor;
  params.length_m = 200;
  params.max_scans = 30;
  const cfear::sim::SimulatedSequence sim(params);
  auto featuresOf = [&](std::size_t i) {
    pcl::PointCloud<cfear::PointRadar>::Ptr cloud(new pcl::PointCloud<cfear::PointRadar>);
    cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
    filter.filterScan(sim.read(i), *cloud);
    cfear::GridNormalEstimation<cfear::PointRadar> est;
    est.setInputCloud(cloud);
    Surface::Ptr out(new Surface);
    est.compute(*out);
    return out;
  };
  Registration reg;
  reg.setInputSource(featuresOf(25));
  reg.setInputTarget(featuresOf(24));
  const Eigen::Matrix4f guess = planar(2.0, 0.0, 0.0);
  Surface aligned;
  reg.align(aligned, guess);
  EXPECT_FALSE(reg.hasConverged());
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kDegenerate)
      << cfear::stopReasonName(reg.getStopReason());
  EXPECT_TRUE(reg.getFinalTransformation().isApprox(guess));
  std::printf("corridor normal spread %.4f (threshold %.2f)\n", reg.getResult().normal_spread,
              reg.getRegistrationParams().min_normal_spread);
}

}  // namespace
