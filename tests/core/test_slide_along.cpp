// slideAlong (slide_along.h) on a synthetic guard-rail road whose answer is known: a rail
// sampled every 10 cm, posts every 4 m behind it and a few blobs of clutter, seen from a
// keyframe and from the scan 2.3 m further on. From a start 0.8 m off along the road it must
// find the shift back to the truth; with the rail alone nothing fixes it and it must say so.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

cfear::PointOccupancy keyframeBitmap(const Road& road, const cfear::SlideParams& params) {
  cfear::PointOccupancy keyframe;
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
  const cfear::PointOccupancy keyframe = keyframeBitmap(road, params);
  const Se2 truth = kTruth;
  for (const double error_m : {0.8, -1.1, 0.0}) {
    const Se2 start{truth.x_m + error_m, truth.y_m, truth.yaw_rad};
    const cfear::SlideResult r =
        cfear::slideAlong(road.seenFrom(truth), {{&keyframe, kKeyframePose}}, start,
                          Eigen::Vector2d::UnitX(), params);
    ASSERT_TRUE(r.found) << error_m;
    EXPECT_NEAR(r.shift_m, -error_m, 0.06) << error_m;  // one step of 5 cm, and rounding
    EXPECT_GT(r.prominence, params.min_prominence);
    // The rail's ~1,600 points land at every shift: left out, only posts and clutter scored.
    EXPECT_LT(r.informative, 400);
    EXPECT_GT(r.informative, 50);
  }
}

TEST(SlideAlong, ARailAloneFixesNothing) {
  const Road road = guardRailRoad(false);
  const cfear::SlideParams params;
  const cfear::PointOccupancy keyframe = keyframeBitmap(road, params);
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
  cfear::PointOccupancy never_built;
  const RadarPoints points = guardRailRoad(true).seenFrom(Se2{});
  EXPECT_FALSE(
      cfear::slideAlong(points, {{&never_built, Se2{}}}, Se2{}, Eigen::Vector2d::UnitX(), params)
          .found);
  cfear::PointOccupancy keyframe;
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

}  // namespace
