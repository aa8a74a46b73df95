// A keyframe recycled from the odometry's FIFO (Keyframe::rebuild) must be the keyframe a fresh
// construction gives, bit for bit: its surface points, its world-frame targets, its hash grid's
// answers and its neighbour lists. Rebuilt from a smaller set than it held, a keyframe that
// kept its previous use's tail still registers, only wrongly (with such a bug at 36bc9d0, highway 2
// km seed 8 went from 0.64 % to 53.8 % drift), so the sizes and the bits are checked in both
// directions.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "cfear/registration/keyframe.h"
#include "simulated_features.h"

namespace {

using cfear::Keyframe;
using cfear::RegistrationParams;
using cfear::Se2;
using cfear::SurfaceFeature;

bool sameBits(const SurfaceFeature& a, const SurfaceFeature& b) {
  return a.mean == b.mean && a.normal == b.normal && a.covariance == b.covariance &&
         a.num_points == b.num_points && a.planarity == b.planarity &&
         a.mean_intensity == b.mean_intensity;
}

// Everything the registration reads of a keyframe, compared with a fresh one's.
void expectSameKeyframe(const Keyframe& got, const Keyframe& fresh, const char* what) {
  SCOPED_TRACE(what);
  const cfear::KeyframeView g = got.view(), f = fresh.view();
  ASSERT_EQ(g.features->size(), f.features->size());
  for (std::size_t i = 0; i < f.features->size(); ++i)
    ASSERT_TRUE(sameBits((*g.features)[i], (*f.features)[i])) << "feature " << i;
  EXPECT_EQ(g.pose.x_m, f.pose.x_m);
  EXPECT_EQ(g.pose.yaw_rad, f.pose.yaw_rad);
  ASSERT_NE(g.targets, nullptr);
  ASSERT_EQ(g.targets->size(), f.targets->size());
  for (std::size_t i = 0; i < f.targets->size(); ++i) {
    const cfear::TargetFeature &a = (*g.targets)[i], &b = (*f.targets)[i];
    ASSERT_TRUE(a.mean == b.mean && a.normal == b.normal && a.information == b.information)
        << "target " << i;
  }
  const auto gl = g.index->neighbourLists(), fl = f.index->neighbourLists();
  ASSERT_NE(gl.begin, nullptr);
  EXPECT_EQ(gl.reach_m, fl.reach_m);
  const std::size_t n = f.features->size();
  ASSERT_EQ(gl.begin[n], fl.begin[n]) << "neighbour list length";
  for (std::size_t j = 0; j < n; ++j) {
    ASSERT_EQ(gl.x_m[j], fl.x_m[j]);
    ASSERT_EQ(gl.y_m[j], fl.y_m[j]);
    ASSERT_EQ(gl.begin[j], fl.begin[j]) << "feature " << j;
  }
  for (std::uint32_t k = 0; k < fl.begin[n]; ++k) {
    ASSERT_EQ(gl.neighbour[k], fl.neighbour[k]);
    ASSERT_EQ(gl.distance_m[k], fl.distance_m[k]);
  }
  // The nearest surface point within each stage's radius, on a 1 m lattice over the scene
  // and beyond it: where the fresh keyframe has none, the recycled one must have none either.
  int found = 0;
  for (float x = -120; x <= 120; x += 1.0f) {
    for (float y = -120; y <= 120; y += 1.0f) {
      for (const float radius : {1.0f, 3.0f}) {
        int gi = -1, fi = -1;
        float gd = 0, fd = 0;
        const bool gh = g.index->nearestWithin(x, y, radius, gi, gd);
        const bool fh = f.index->nearestWithin(x, y, radius, fi, fd);
        ASSERT_EQ(gh, fh) << "at " << x << ", " << y << " radius " << radius;
        if (!fh) continue;
        ++found;
        ASSERT_EQ(gi, fi) << "at " << x << ", " << y;
        ASSERT_EQ(gd, fd);
      }
    }
  }
  EXPECT_GT(found, 500) << "the lattice must reach the surface points";
}

struct Sets {
  std::vector<SurfaceFeature> large, small;
};

Sets twoSets() {
  cfear::sim::SimulationParams params;
  params.length_m = 300;
  params.max_scans = 40;
  const cfear::sim::SimulatedSequence sim(params);
  Sets sets;
  sets.large = cfear::test::surfacePointsOf(sim, 30);
  // Another scan's surface points, cut to well under the first's count.
  sets.small = cfear::test::surfacePointsOf(sim, 38);
  sets.small.resize(sets.large.size() / 3);
  return sets;
}

TEST(Keyframe, RebuiltFromASmallerSetIsAFreshKeyframe) {
  const Sets sets = twoSets();
  ASSERT_GT(sets.large.size(), 60u);
  ASSERT_LT(sets.small.size() * 2, sets.large.size());
  const RegistrationParams params;
  const Se2 pose{12, -7, 0.6};
  Keyframe recycled(sets.large, Se2{3, 4, -0.5}, params);
  recycled.rebuild(sets.small, pose, params);
  EXPECT_EQ(recycled.features().size(), sets.small.size());
  expectSameKeyframe(recycled, Keyframe(sets.small, pose, params), "large -> small");
}

TEST(Keyframe, RebuiltFromALargerSetIsAFreshKeyframe) {
  const Sets sets = twoSets();
  const RegistrationParams params;
  const Se2 pose{-40, 25, -2.2};
  Keyframe recycled(sets.small, Se2{}, params);
  recycled.rebuild(sets.large, pose, params);
  expectSameKeyframe(recycled, Keyframe(sets.large, pose, params), "small -> large");
  // And back down, then up again, as the FIFO recycles the same keyframe all drive long.
  recycled.rebuild(sets.small, pose, params);
  expectSameKeyframe(recycled, Keyframe(sets.small, pose, params), "-> small again");
  recycled.rebuild(sets.large, pose, params);
  expectSameKeyframe(recycled, Keyframe(sets.large, pose, params), "-> large again");
}

TEST(Keyframe, RebuiltWithOtherParametersTakesTheirTargetsAndGrid) {
  const Sets sets = twoSets();
  RegistrationParams p2d, p2l;
  p2l.cost = cfear::CostType::kP2L;
  p2l.first_radius_m = 6.0;  // a wider grid cell
  Keyframe recycled(sets.large, Se2{}, p2d);
  recycled.rebuild(sets.large, Se2{1, 2, 0.3}, p2l);
  expectSameKeyframe(recycled, Keyframe(sets.large, Se2{1, 2, 0.3}, p2l), "p2d -> p2l");
}

}  // namespace
