// PointToDistributionRegistration as an ICP or NDT user drives it (docs/pcl.md): the settings
// of pcl::Registration, ICP and NDT are honoured, mapped or refused with one warning each,
// setIndices() selects the source points registered, PCL's other common point types link,
// and the slide along a weak direction (docs/method.md M16-M18) is there as an option.
// The scene is a synthetic road whose answer is known: two guard rails sampled every 10 cm,
// posts every 4 m behind them and blobs of clutter, seen from a keyframe and from 2.3 m on.
#include <gtest/gtest.h>
#include <pcl/registration/correspondence_rejection_distance.h>
#include <pcl/registration/correspondence_rejection_one_to_one.h>

#include <cmath>
#include <random>
#include <string>

#include "cfear/pcl/point_to_distribution_registration.h"
#include "consumer/pcl/room.h"  // the scene that fixes every direction

namespace {

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr roadSeenFrom(double x_m, bool posts_and_clutter) {
  std::vector<Eigen::Vector2d> world;
  for (const double side : {-6.5, 6.5})
    for (double x = -80; x <= 80; x += 0.1) world.push_back({x, side});
  if (posts_and_clutter) {
    for (const double side : {-6.7, 6.7})
      for (double x = -80; x <= 80; x += 4.0)
        for (const double dy : {-0.05, 0.0, 0.05}) world.push_back({x, side + dy});
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> along(-50, 50), across(8, 40), sign(-1, 1);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector2d c(along(rng), (sign(rng) < 0 ? -1 : 1) * across(rng));
      for (const double d : {-0.1, 0.0, 0.1}) world.push_back(c + Eigen::Vector2d(d, 0));
    }
  }
  typename pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>);
  for (const Eigen::Vector2d& p : world) {
    PointT q;
    q.x = static_cast<float>(p.x() - x_m);
    q.y = static_cast<float>(p.y());
    q.z = 0;
    cloud->push_back(q);
  }
  return cloud;
}

Eigen::Matrix4f shiftX(float x_m) {
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T(0, 3) = x_m;
  return T;
}

// The scan 2.3 m on from the keyframe, started 0.8 m ahead of the truth.
constexpr float kTruth_m = 2.3f, kGuess_m = 3.1f;

TEST(RegistrationSlideAlong, OptionTakesAWeakRoadToTheTruthAlongIt) {
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> reg;
  reg.setInputTarget(roadSeenFrom<pcl::PointXYZ>(0, true));
  reg.setInputSource(roadSeenFrom<pcl::PointXYZ>(kTruth_m, true));
  Cloud aligned;
  EXPECT_FALSE(reg.getSlideAlong());  // off unless asked for
  reg.align(aligned, shiftX(kGuess_m));
  // CFEAR alone: the rails fix the cross-track position and yaw, nothing the along-track one.
  EXPECT_EQ(reg.getStopReason(), cfear::StopReason::kDegenerate)
      << cfear::stopReasonName(reg.getStopReason());
  EXPECT_FALSE(reg.hasConverged());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), kGuess_m, 1e-4);
  EXPECT_FALSE(reg.getSlideResult().found);

  reg.setSlideAlong(true);
  reg.align(aligned, shiftX(kGuess_m));
  ASSERT_TRUE(reg.getSlideResult().found);
  EXPECT_TRUE(reg.hasConverged());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), kTruth_m, 0.06);  // a step of 5 cm, rounding
  EXPECT_NEAR(reg.getFinalTransformation()(1, 3), 0.0, 0.05);
  EXPECT_NEAR(aligned[0].x, (*reg.getInputSource())[0].x + reg.getFinalTransformation()(0, 3),
              1e-4);
}

TEST(RegistrationSlideAlong, RailsAloneFixNothingAndTheSlideSaysSo) {
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> reg;
  reg.setSlideAlong(true);
  reg.setInputTarget(roadSeenFrom<pcl::PointXYZ>(0, false));
  reg.setInputSource(roadSeenFrom<pcl::PointXYZ>(kTruth_m, false));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg.align(aligned, shiftX(kGuess_m));
  EXPECT_FALSE(reg.getSlideResult().found);
  EXPECT_FALSE(reg.hasConverged());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), kGuess_m, 1e-4);
}

// An NDT user's settings: setResolution is the surface points' grid, setStepSize and
// setOulierRatio are kept (so the code compiles and reads back) and warned about once.
TEST(RegistrationPclSettings, NdtSettingsAreMappedOrWarnedAboutOnce) {
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> ndt;
  EXPECT_FLOAT_EQ(ndt.getResolution(), 3.0f);
  ndt.setResolution(2.0f);
  EXPECT_DOUBLE_EQ(ndt.getFeatureParams().grid_resolution_m, 2.0);
  testing::internal::CaptureStderr();
  ndt.setStepSize(0.2);
  ndt.setStepSize(0.3);
  ndt.setOulierRatio(0.4);
  const std::string warnings = testing::internal::GetCapturedStderr();
  EXPECT_DOUBLE_EQ(ndt.getStepSize(), 0.3);
  EXPECT_DOUBLE_EQ(ndt.getOulierRatio(), 0.4);
  EXPECT_EQ(warnings.find("setStepSize is ignored"), warnings.rfind("setStepSize is ignored"));
  EXPECT_NE(warnings.find("setStepSize is ignored"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("setOulierRatio is ignored"), std::string::npos) << warnings;

  ndt.setInputTarget(roomSeenFrom<pcl::PointXYZ>(0, 0));
  ndt.setInputSource(roomSeenFrom<pcl::PointXYZ>(1.0, -0.5));
  ndt.setMaximumIterations(7);
  ndt.setTransformationEpsilon(0.01);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  ndt.align(aligned);
  ASSERT_TRUE(ndt.hasConverged()) << cfear::stopReasonName(ndt.getStopReason());
  EXPECT_NEAR(ndt.getFinalTransformation()(0, 3), 1.0, 0.02);
  EXPECT_NEAR(ndt.getFinalTransformation()(1, 3), -0.5, 0.02);
  EXPECT_GE(ndt.getFinalNumIteration(), 1);
  EXPECT_LE(ndt.getFinalNumIteration(), 7);
  EXPECT_EQ(ndt.getFinalNumIteration(), ndt.getResult().outer_iterations);
  EXPECT_DOUBLE_EQ(ndt.getRegistrationParams().translation_epsilon_m, 0.1);
}

// PCL's rotation epsilon is the cosine of the rotation that still goes on.
TEST(RegistrationPclSettings, RotationEpsilonIsACosine) {
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> reg;
  const double ours = reg.getRegistrationParams().rotation_epsilon_rad;
  reg.setTransformationRotationEpsilon(std::cos(0.002));
  EXPECT_NEAR(reg.getRegistrationParams().rotation_epsilon_rad, 0.002, 1e-9);
  reg.setTransformationRotationEpsilon(0);  // PCL's default: ours stays
  EXPECT_DOUBLE_EQ(reg.getRegistrationParams().rotation_epsilon_rad, ours);
}

// An ICP user's rejectors are refused, with one warning, whether added on the class or
// through a pcl::Registration pointer, and the result is the one without them.
TEST(RegistrationPclSettings, RejectorsAreRefusedWithOneWarning) {
  const auto target = roomSeenFrom<pcl::PointXYZ>(0, 0);
  const auto source = roomSeenFrom<pcl::PointXYZ>(0.6, 0.4);
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> plain, with;
  pcl::PointCloud<pcl::PointXYZ> aligned;
  plain.setInputTarget(target);
  plain.setInputSource(source);
  plain.align(aligned);
  ASSERT_TRUE(plain.hasConverged());

  testing::internal::CaptureStderr();
  auto distance = std::make_shared<pcl::registration::CorrespondenceRejectorDistance>();
  distance->setMaximumDistance(0.01f);  // would reject every match at the start
  with.addCorrespondenceRejector(distance);
  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>& base = with;
  base.addCorrespondenceRejector(
      std::make_shared<pcl::registration::CorrespondenceRejectorOneToOne>());
  with.setRANSACOutlierRejectionThreshold(0.2);
  with.setInputTarget(target);
  with.setInputSource(source);
  with.align(aligned);
  with.align(aligned);
  const std::string warnings = testing::internal::GetCapturedStderr();
  const std::string refused = "correspondence rejectors are refused";
  EXPECT_NE(warnings.find(refused), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find(refused), warnings.rfind(refused)) << warnings;
  EXPECT_NE(warnings.find("RANSAC settings are ignored"), std::string::npos) << warnings;
  ASSERT_TRUE(with.hasConverged());
  EXPECT_TRUE(with.getFinalTransformation().isApprox(plain.getFinalTransformation(), 1e-6f));
}

// setIndices(): only the selected source points are registered and returned, as in PCL's
// registrations. The room's points come first; after them, a copy of the room 3 m off,
// which would pull the estimate away if it were used.
TEST(RegistrationPclSettings, IndicesSelectTheSourcePoints) {
  auto source = roomSeenFrom<pcl::PointXYZ>(0.7, -0.3);
  const std::size_t room = source->size();
  *source += *roomSeenFrom<pcl::PointXYZ>(3.7, 2.7);
  auto indices = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < room; ++i) indices->push_back(static_cast<int>(i));
  cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ> reg;
  reg.setInputTarget(roomSeenFrom<pcl::PointXYZ>(0, 0));
  reg.setInputSource(source);
  reg.setIndices(indices);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg.align(aligned);
  ASSERT_TRUE(reg.hasConverged()) << cfear::stopReasonName(reg.getStopReason());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), 0.7, 0.02);
  EXPECT_NEAR(reg.getFinalTransformation()(1, 3), -0.3, 0.02);
  ASSERT_EQ(aligned.size(), room);
  EXPECT_NEAR(aligned[5].x, (reg.getFinalTransformation() * (*source)[5].getVector4fMap())(0),
              1e-4);
}

// PCL's other common point types with x, y, z are compiled into the library: these link
// without PCL_NO_PRECOMPILE, and register the room alike.
template <typename PointT>
void registersTheRoom() {
  cfear::PointToDistributionRegistration<PointT, PointT> reg;
  reg.setInputTarget(roomSeenFrom<PointT>(0, 0));
  reg.setInputSource(roomSeenFrom<PointT>(-0.4, 0.9));
  pcl::PointCloud<PointT> aligned;
  reg.align(aligned);
  ASSERT_TRUE(reg.hasConverged()) << cfear::stopReasonName(reg.getStopReason());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), -0.4, 0.02);
  EXPECT_NEAR(reg.getFinalTransformation()(1, 3), 0.9, 0.02);
}

TEST(RegistrationPclSettings, PclsCommonPointTypesLink) {
  registersTheRoom<pcl::PointXYZ>();
  registersTheRoom<pcl::PointXYZI>();
  registersTheRoom<pcl::PointXYZINormal>();
  registersTheRoom<pcl::PointNormal>();
  registersTheRoom<pcl::PointXYZRGB>();
}

}  // namespace
