// The core's HashGrid (cfear/features/hash_grid.h) on its own, against a brute-force search
// over the same points: the nearest within a radius, the k nearest and all within a radius
// must be exactly the brute force's (same indices, same squared distances, ties to the lower
// index), on clustered and uniform points, for cells from a tenth of the radius to ten times
// it (the registration's fast path at 2.1 x the radius among them), with points beyond the
// hashable range and non-finite ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cfear/features/hash_grid.h"

namespace {

using cfear::HashGrid;

std::vector<HashGrid::Neighbour> bruteForce(const std::vector<HashGrid::Point>& points, float x,
                                            float y, float radius) {
  std::vector<HashGrid::Neighbour> out;
  for (const auto& p : points) {
    const float dx = p.x_m - x, dy = p.y_m - y, d2 = dx * dx + dy * dy;
    if (std::isfinite(d2) && d2 <= radius * radius) out.push_back({d2, p.index});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Radar-like points: most in clusters (structure), some spread, on a grid of 5 cm so that
// equal distances (the tie rule) occur.
std::vector<HashGrid::Point> scene(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> wide(-80, 80), jitter(-1.5f, 1.5f);
  std::vector<HashGrid::Point> points;
  for (std::size_t i = 0; i < n; ++i) {
    float x = wide(rng), y = wide(rng);
    if (i % 4 != 0 && !points.empty()) {  // near an earlier point
      x = points[rng() % points.size()].x_m + jitter(rng);
      y = points[rng() % points.size()].y_m + jitter(rng);
    }
    points.push_back({std::round(x * 20) / 20, std::round(y * 20) / 20, static_cast<int>(i)});
  }
  return points;
}

TEST(HashGrid, NearestWithinIsTheBruteForceNearestForEveryCellSize) {
  const auto points = scene(1, 3000);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> query(-85, 85);
  for (const float radius : {1.5f, 2.0f, 4.0f}) {
    for (const double cell_over_radius : {0.1, 0.5, 1.0, 2.1, 3.0, 10.0}) {
      HashGrid grid(radius * cell_over_radius);
      grid.build(points);
      ASSERT_EQ(grid.size(), points.size());
      int found = 0;
      for (int q = 0; q < 2000; ++q) {
        const float x = query(rng), y = query(rng);
        const auto expected = bruteForce(points, x, y, radius);
        int index = -1;
        float d2 = -1;
        const bool hit = grid.nearestWithin(x, y, radius, index, d2);
        ASSERT_EQ(hit, !expected.empty()) << radius << " " << cell_over_radius;
        if (!hit) continue;
        ++found;
        EXPECT_EQ(index, expected[0].index) << "query " << x << ", " << y;
        EXPECT_EQ(d2, expected[0].sqr_distance);
      }
      EXPECT_GT(found, 200);  // the queries did land near points
    }
  }
}

TEST(HashGrid, NearestKAndWithinRadiusAreTheBruteForceLists) {
  const auto points = scene(3, 2000);
  HashGrid grid(3.0);
  grid.build(points);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> query(-85, 85);
  std::vector<HashGrid::Neighbour> got;
  for (int q = 0; q < 300; ++q) {
    const float x = query(rng), y = query(rng);
    const auto all = bruteForce(points, x, y, std::numeric_limits<float>::max() / 4);
    for (const int k : {1, 5, 40}) {
      grid.nearestK(x, y, k, got);
      ASSERT_EQ(got.size(), static_cast<std::size_t>(k));
      for (int i = 0; i < k; ++i) EXPECT_EQ(got[i], all[i]) << "k " << k << " rank " << i;
    }
    for (const double radius : {0.5, 2.0, 7.5}) {
      const auto expected = bruteForce(points, x, y, static_cast<float>(radius));
      grid.withinRadius(x, y, radius, 0, true, got);
      EXPECT_EQ(got, expected) << "radius " << radius;
      grid.withinRadius(x, y, radius, 3, true, got);  // max_nn: the 3 nearest of them
      const std::vector<HashGrid::Neighbour> first(
          expected.begin(), expected.begin() + std::min<std::size_t>(3, expected.size()));
      EXPECT_EQ(got, first);
      int visited = 0;
      grid.forEachWithin(x, y, static_cast<float>(radius), [&](int, float d2) {
        ++visited;
        EXPECT_LE(d2, radius * radius);
      });
      EXPECT_EQ(visited, static_cast<int>(expected.size()));
    }
  }
}

// Points too far out to hash are kept and found; non-finite ones are not stored; ties go to
// the lower index; bad queries find nothing.
TEST(HashGrid, FarPointsNonFinitePointsTiesAndBadQueries) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<HashGrid::Point> points = {
      {1e12f, 0, 0}, {nan, 1, 1}, {2, std::numeric_limits<float>::infinity(), 2},
      {1, 0, 7},     {-1, 0, 3},  {0, 1, 5},
      {1e12f, 2, 9}};
  HashGrid grid(2.0);
  grid.build(points);
  EXPECT_EQ(grid.size(), 5u);  // the NaN and the infinite point left out
  int index = -1;
  float d2 = 0;
  ASSERT_TRUE(grid.nearestWithin(0, 0, 1.5f, index, d2));
  EXPECT_EQ(index, 3);  // three at distance 1: the lowest index wins
  EXPECT_EQ(d2, 1.0f);
  ASSERT_TRUE(grid.nearestWithin(1e12f, 1.5f, 1.0f, index, d2));
  EXPECT_EQ(index, 9);  // beyond the hashable range, still found
  EXPECT_FALSE(grid.nearestWithin(nan, 0, 1.5f, index, d2));
  EXPECT_FALSE(grid.nearestWithin(0, 0, 0.0f, index, d2));
  EXPECT_FALSE(grid.nearestWithin(0, 0, nan, index, d2));
  std::vector<HashGrid::Neighbour> out;
  grid.nearestK(nan, 0, 3, out);
  EXPECT_TRUE(out.empty());
  grid.nearestK(0, 0, 0, out);
  EXPECT_TRUE(out.empty());
  EXPECT_THROW(HashGrid(0.0), std::invalid_argument);
  EXPECT_THROW(HashGrid(-1.0), std::invalid_argument);
  EXPECT_THROW(HashGrid(std::numeric_limits<double>::infinity()), std::invalid_argument);
  grid.clear();
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_FALSE(grid.nearestWithin(0, 0, 1.5f, index, d2));
}

}  // namespace
