// Motion compensation (docs/method.md, step 2, eq. M2) against answers worked out by hand: a
// point seen a fraction s of the sweep after mid-sweep moves by s times the sweep's motion,
// rotation and translation alike; points at mid-sweep stay; a sweep without duration moves
// nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "cfear/features/motion_compensation.h"

namespace {

cfear::RadarPoint at(float x, float y, float time_offset_s) { return {x, y, 90.0f, time_offset_s}; }

// Translation only: 2 m forward over a 0.25 s sweep. A point seen at the end of the sweep
// (+0.125 s, s = 0.5) was seen from 1 m further on, so in mid-sweep coordinates it lies 1 m
// further ahead; one seen at the start (s = -0.5) 1 m nearer; at mid-sweep, unchanged.
TEST(MotionCompensation, TranslationMovesEachPointByItsShareOfTheSweep) {
  cfear::RadarPoints points = {at(10, 5, 0.125f), at(10, 5, -0.125f), at(10, 5, 0.0f),
                               at(-3, 7, 0.0625f)};
  cfear::compensateMotion(points, {2.0, 0.0, 0.0}, 0.25);
  EXPECT_FLOAT_EQ(points[0].x_m, 11.0f);
  EXPECT_FLOAT_EQ(points[0].y_m, 5.0f);
  EXPECT_FLOAT_EQ(points[1].x_m, 9.0f);
  EXPECT_FLOAT_EQ(points[2].x_m, 10.0f);
  EXPECT_FLOAT_EQ(points[2].y_m, 5.0f);
  EXPECT_FLOAT_EQ(points[3].x_m, -2.5f);  // s = 0.25: a quarter of the 2 m
  EXPECT_FLOAT_EQ(points[3].y_m, 7.0f);
}

// Rotation only: 0.2 rad over the sweep. A point 10 m ahead seen at the end of the sweep is
// rotated by +0.1 rad about the sensor, one seen at the start by -0.1 rad; the range stays.
TEST(MotionCompensation, RotationTurnsEachPointByItsShareOfTheSweep) {
  cfear::RadarPoints points = {at(10, 0, 0.125f), at(10, 0, -0.125f)};
  cfear::compensateMotion(points, {0.0, 0.0, 0.2}, 0.25);
  EXPECT_NEAR(points[0].x_m, 10 * std::cos(0.1), 1e-5);
  EXPECT_NEAR(points[0].y_m, 10 * std::sin(0.1), 1e-5);
  EXPECT_NEAR(points[1].x_m, 10 * std::cos(-0.1), 1e-5);
  EXPECT_NEAR(points[1].y_m, 10 * std::sin(-0.1), 1e-5);
  EXPECT_NEAR(std::hypot(points[0].x_m, points[0].y_m), 10.0, 1e-5);
}

// Both at once, p' = R(s yaw) p + s t: rotate first, then translate.
TEST(MotionCompensation, RotationThenTranslation) {
  cfear::RadarPoints points = {at(0, 20, 0.1f)};
  const double s = 0.1 / 0.25, yaw = s * 0.3;
  cfear::compensateMotion(points, {3.0, -1.0, 0.3}, 0.25);
  EXPECT_NEAR(points[0].x_m, -20 * std::sin(yaw) + s * 3.0, 1e-5);
  EXPECT_NEAR(points[0].y_m, 20 * std::cos(yaw) - s * 1.0, 1e-5);
  EXPECT_EQ(points[0].intensity, 90.0f);
  EXPECT_EQ(points[0].time_offset_s, 0.1f);
}

TEST(MotionCompensation, NoSweepDurationMovesNothing) {
  cfear::RadarPoints points = {at(4, 4, 0.1f)};
  cfear::compensateMotion(points, {3.0, -1.0, 0.3}, 0.0);
  EXPECT_EQ(points[0].x_m, 4.0f);
  cfear::compensateMotion(points, {3.0, -1.0, 0.3}, NAN);
  EXPECT_EQ(points[0].y_m, 4.0f);
}

}  // namespace
