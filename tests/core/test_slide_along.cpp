// slideAlong (slide_along.h) on synthetic roads whose answer is known: a rail sampled every
// 10 cm, posts every 4 m behind it and a few blobs of clutter, seen from a keyframe and from
// the scan 2.3 m further on. From a start 0.8 m off along the road it must find the shift back
// to the truth; with the rail alone nothing fixes it and it must say so, also when the rail is
// sampled as a radar samples it (at its azimuths, so that its points sit at places fixed to
// the sensor); and a car that drives along with the sensor must not win over static structure
// when the keyframes are of different ages; and where two groups of points agree on two
// shifts less than a metre apart (traffic that moved, or structure repeated along the road),
// the slide must not pick one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfear/angles.h"
#include "cfear/registration/slide_along.h"

namespace {

using cfear::RadarPoints;
using cfear::Se2;

struct Road {
  std::vector<Eigen::Vector2d> world;
  RadarPoints seenFrom(const Se2& pose) const {
    RadarPoints out;
    const Se2 inverse = cfear::between(pose, Se2{});
    for (const Eigen::Vector2d& p : world) {
      const Eigen::Vector2d q = inverse.rotation() * p + inverse.translation();
      out.push_back({static_cast<float>(q.x()), static_cast<float>(q.y()), 90.0f, 0.0f});
    }
    return out;
  }
};

// The keyframe 10 m along the road, the scan at 12.3 m: the truth the slide must find.
const Se2 kKeyframePose{10, 0, 0}, kTruth{12.3, 0, 0};

cfear::PointField keyframeBitmap(const Road& road, const cfear::SlideParams& params) {
  cfear::PointField keyframe;
  keyframe.build(road.seenFrom(kKeyframePose), params);
  return keyframe;
}

Road guardRailRoad(bool posts_and_clutter) {
  Road road;
  for (double x = -80; x <= 80; x += 0.1) road.world.push_back({x, -6.5});
  if (!posts_and_clutter) return road;
  for (double x = -80; x <= 80; x += 4.0)
    for (const double dy : {-0.05, 0.0, 0.05}) road.world.push_back({x, -6.7 + dy});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(-50, 50), across(8, 40);
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector2d c(along(rng), across(rng));
    for (const double d : {-0.1, 0.0, 0.1}) road.world.push_back(c + Eigen::Vector2d(d, 0));
  }
  return road;
}

TEST(SlideAlong, FindsTheShiftAlongAGuardRailRoadFromPostsAndClutter) {
  const Road road = guardRailRoad(true);
  const cfear::SlideParams params;
  const cfear::PointField keyframe = keyframeBitmap(road, params);
  const Se2 truth = kTruth;
  for (const double error_m : {0.8, -1.1, 0.0}) {
    const Se2 start{truth.x_m + error_m, truth.y_m, truth.yaw_rad};
    const cfear::SlideResult r =
        cfear::slideAlong(road.seenFrom(truth), {{&keyframe, kKeyframePose}}, start,
                          Eigen::Vector2d::UnitX(), params);
    ASSERT_TRUE(r.found) << error_m;
    EXPECT_NEAR(r.shift_m, -error_m, 0.06) << error_m;  // one step of 5 cm, and rounding
    EXPECT_GT(r.prominence, params.min_prominence);
    // The rail's ~1,000 points within reach lie on a line along the road: left out, only the
    // clutter is scored (the posts stand 0.2 m behind the rail, in the band beside it).
    EXPECT_LT(r.informative, 100);
    EXPECT_GT(r.informative, 20);
  }
}

TEST(SlideAlong, ARailAloneFixesNothing) {
  const Road road = guardRailRoad(false);
  const cfear::SlideParams params;
  const cfear::PointField keyframe = keyframeBitmap(road, params);
  const Se2 truth = kTruth;
  const cfear::SlideResult r =
      cfear::slideAlong(road.seenFrom(truth), {{&keyframe, kKeyframePose}},
                        Se2{truth.x_m + 0.8, 0, 0}, Eigen::Vector2d::UnitX(), params);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.shift_m, 0.0);
  // Across the rail the same points do fix the offset: the search is along the direction given.
  const cfear::SlideResult across =
      cfear::slideAlong(road.seenFrom(truth), {{&keyframe, kKeyframePose}}, Se2{truth.x_m, 0.4, 0},
                        Eigen::Vector2d::UnitY(), params);
  ASSERT_TRUE(across.found);
  EXPECT_NEAR(across.shift_m, -0.4, 0.06);
}

TEST(SlideAlong, NothingToScoreFindsNothing) {
  const cfear::SlideParams params;
  cfear::PointField never_built;
  const RadarPoints points = guardRailRoad(true).seenFrom(Se2{});
  EXPECT_FALSE(
      cfear::slideAlong(points, {{&never_built, Se2{}}}, Se2{}, Eigen::Vector2d::UnitX(), params)
          .found);
  cfear::PointField keyframe;
  keyframe.build(points, params);
  EXPECT_FALSE(
      cfear::slideAlong({}, {{&keyframe, Se2{}}}, Se2{}, Eigen::Vector2d::UnitX(), params).found);
  EXPECT_FALSE(cfear::slideAlong(points, {}, Se2{}, Eigen::Vector2d::UnitX(), params).found);
  // Points with NaN coordinates are skipped, not scored.
  RadarPoints nan_points(10, {std::nanf(""), 1.0f, 90.0f, 0.0f});
  EXPECT_FALSE(
      cfear::slideAlong(nan_points, {{&keyframe, Se2{}}}, Se2{}, Eigen::Vector2d::UnitX(), params)
          .found);
}

// A straight barrier 8 m to the right as a radar at `pose` samples it: one point where each of
// 400 azimuths meets it, out to 60 m. Far along the road the points are metres apart, at
// places that move with the sensor.
RadarPoints barrierAsSampled(const Se2& pose) {
  RadarPoints out;
  for (int a = 0; a < 400; ++a) {
    const double theta = cfear::kTwoPi * (a + 0.5) / 400;
    const double s = std::sin(theta);
    if (s > -1e-3) continue;  // the barrier is on the right (y < 0)
    const double range = (-8.0 - pose.y_m) / s;
    if (range > 60) continue;
    out.push_back(
        {static_cast<float>(range * std::cos(theta)), static_cast<float>(range * s), 100.0f, 0.0f});
  }
  return out;
}

TEST(SlideAlong, ABarrierSampledAtTheRadarsAzimuthsDoesNotHoldTheEstimateBack) {
  // The estimate is stuck at the keyframe (the scan thinks it has not moved) while the car is
  // 27 m further on: the barrier's points land on the keyframe's at no shift, because both
  // were sampled at the same azimuths. They are on a line along the road and must not count.
  const cfear::SlideParams params;
  cfear::PointField keyframe;
  keyframe.build(barrierAsSampled(kKeyframePose), params);
  const Se2 stuck{kKeyframePose.x_m + 0.3, 0, 0};
  const cfear::SlideResult r =
      cfear::slideAlong(barrierAsSampled(Se2{37, 0, 0}), {{&keyframe, kKeyframePose}}, stuck,
                        Eigen::Vector2d::UnitX(), params);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.informative, 0);
}

TEST(SlideAlong, StaticStructureWinsOverACarDrivingAlongWithTheSensor) {
  // Trees beside the road, and a car 3.65 m to the left that keeps pace with the sensor (the
  // same place in the sensor's frame in every scan): against one keyframe the car says "no
  // shift", the trees say the truth. Three keyframes taken 3 m apart: the trees agree on all
  // three, the car on each at another shift.
  Road trees;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> along(-60, 60), across(12, 35);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d c(along(rng), (i % 2 ? 1 : -1) * across(rng));
    for (const double d : {-0.2, -0.1, 0.0, 0.1, 0.2})
      trees.world.push_back(c + Eigen::Vector2d(0, d));
  }
  const auto withCar = [](RadarPoints points) {
    for (double x = -2.2; x <= 2.2; x += 0.05)
      for (const double y : {2.75, 4.55})
        points.push_back({static_cast<float>(x), static_cast<float>(y), 120.0f, 0.0f});
    return points;
  };
  const cfear::SlideParams params;
  const Se2 poses[3] = {{10, 0, 0}, {7, 0, 0}, {4, 0, 0}};  // newest first
  cfear::PointField fields[3];
  std::vector<cfear::SlideTarget> targets;
  for (int k = 0; k < 3; ++k) {
    fields[k].build(withCar(trees.seenFrom(poses[k])), params);
    targets.push_back({&fields[k], poses[k]});
  }
  const Se2 truth{11.0, 0, 0};
  const Se2 start{truth.x_m - 0.9, 0, 0};  // the guess 0.9 m short: the car says "stay"
  const RadarPoints scan = withCar(trees.seenFrom(truth));
  const cfear::SlideResult r =
      cfear::slideAlong(scan, targets, start, Eigen::Vector2d::UnitX(), params);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.shift_m, 0.9, 0.06);
}

// Clutter blobs (poles: short across the road, points along it) seen by the keyframe; in the scan,
// `moved_share` of them have moved `moved_m` along the road (cars, or a repeated structure seen one
// period on): two peaks of the score, the truth and the truth plus the move.
struct TwoGroups {
  Road keyframe, scan;
};
TwoGroups twoGroups(int blobs, int moved_every, double moved_m) {
  TwoGroups out;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> along(-40, 40), across(8, 35);
  for (int i = 0; i < blobs; ++i) {
    const Eigen::Vector2d c(along(rng), (i % 2 ? 1 : -1) * across(rng));
    const Eigen::Vector2d moved = c + Eigen::Vector2d(i % moved_every == 0 ? moved_m : 0, 0);
    for (const double d : {-0.1, 0.0, 0.1}) {
      out.keyframe.world.push_back(c + Eigen::Vector2d(0, d));
      out.scan.world.push_back(moved + Eigen::Vector2d(0, d));
    }
  }
  return out;
}

cfear::SlideResult slideOnTwoGroups(const TwoGroups& groups, double error_m) {
  const cfear::SlideParams params;
  const cfear::PointField keyframe = keyframeBitmap(groups.keyframe, params);
  return cfear::slideAlong(groups.scan.seenFrom(kTruth), {{&keyframe, kKeyframePose}},
                           Se2{kTruth.x_m + error_m, 0, 0}, Eigen::Vector2d::UnitX(), params);
}

TEST(SlideAlong, TwoEqualPeaksCloseTogetherDoNotSlide) {
  // Half the blobs moved 0.8 m: as many points say "shift by -0.3 m" as say "by -1.1 m". A
  // peak only five rings from the best is still a rival (the rule looks past four rings).
  for (const double moved_m : {0.8, -0.8, -1.4}) {
    const cfear::SlideResult r = slideOnTwoGroups(twoGroups(40, 2, moved_m), 0.3);
    EXPECT_FALSE(r.found) << "moved " << moved_m << " m: slid by " << r.shift_m;
    EXPECT_LT(r.prominence, cfear::SlideParams{}.min_prominence) << moved_m;
    EXPECT_GT(r.informative, 60) << moved_m;  // the points were scored, and disagreed
  }
}

TEST(SlideAlong, AWeakRivalPeakCloseByStillLetsTheTruthWin) {
  // One blob in four moved 0.8 m: the truth's peak holds three times the points of the rival.
  const cfear::SlideResult r = slideOnTwoGroups(twoGroups(40, 4, 0.8), 0.3);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.shift_m, -0.3, 0.15);  // a pole scores alike within one ring of it
  EXPECT_GT(r.prominence, 0.4);
}

}  // namespace
