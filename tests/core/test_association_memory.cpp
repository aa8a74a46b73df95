// The association's memory (association.h): answering a query from what the last one found
// must give exactly what the hash grid's search gives, for moves between queries from none
// to metres, for every stage radius, with duplicated and nearly coincident keyframe features
// (whose nearest-point discs are empty or tiny) and for queries that find nothing; and it
// must answer most of the queries of a registration's later, narrower associations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfear/registration/association.h"
#include "cfear/registration/keyframe.h"
#include "simulated_features.h"

namespace {

using cfear::Association;
using cfear::AssociationMemory;
using cfear::RegistrationParams;
using cfear::Se2;
using cfear::SurfaceFeature;

using cfear::test::surfacePointsOf;

void expectSameAssociation(const Association& got, const Association& want, const char* what) {
  ASSERT_EQ(got.matches.size(), want.matches.size()) << what;
  for (std::size_t m = 0; m < want.matches.size(); ++m) {
    EXPECT_EQ(got.matches[m].source, want.matches[m].source) << what;
    EXPECT_EQ(got.matches[m].keyframe, want.matches[m].keyframe) << what;
    EXPECT_EQ(got.matches[m].target, want.matches[m].target) << what;
    EXPECT_EQ(got.terms[m].weight, want.terms[m].weight) << what;
  }
  EXPECT_TRUE(got.normal_scatter == want.normal_scatter) << what;
}

TEST(AssociationMemory, AnswersExactlyAsTheSearchDoes) {
  cfear::sim::SimulationParams sp;
  sp.length_m = 300;
  sp.max_scans = 40;
  const cfear::sim::SimulatedSequence sim(sp);
  const auto& gt = *sim.groundTruth();
  const RegistrationParams params;  // radii 4, 2 (and 1.5 for the fine stage)
  // Three keyframes; the first gets exact duplicates and near twins of some of its features.
  std::vector<SurfaceFeature> first = surfacePointsOf(sim, 30);
  const std::size_t original = first.size();
  for (std::size_t i = 0; i < original; i += 7) first.push_back(first[i]);
  for (std::size_t i = 3; i < original; i += 11) {
    SurfaceFeature twin = first[i];
    twin.mean.x() += 1e-6;
    first.push_back(twin);
  }
  const cfear::Keyframe k0(first, Se2::fromMatrix(gt[30].pose), params);
  const cfear::Keyframe k1(surfacePointsOf(sim, 33), Se2::fromMatrix(gt[33].pose), params);
  const cfear::Keyframe k2(surfacePointsOf(sim, 36), Se2::fromMatrix(gt[36].pose), params);
  const std::vector<cfear::KeyframeView> keyframes = {k0.view(), k1.view(), k2.view()};
  const std::vector<const std::vector<cfear::TargetFeature>*> targets = {
      keyframes[0].targets, keyframes[1].targets, keyframes[2].targets};
  const std::vector<SurfaceFeature> source = surfacePointsOf(sim, 38);
  const Se2 truth = Se2::fromMatrix(gt[38].pose);

  std::mt19937 rng(5);
  std::normal_distribution<double> unit;
  for (const double step_m : {0.0, 0.003, 0.05, 0.4, 3.0}) {
    AssociationMemory memory;
    Eigen::Vector3d x(truth.x_m + 0.5, truth.y_m - 0.3, truth.yaw_rad + 0.01);
    std::size_t remembered_before = 0;
    for (const double radius_m : {4.0, 2.0, 2.0, 1.5, 1.5, 1.5, 2.0}) {
      Association want, got;
      cfear::associate(source, keyframes, targets, x, radius_m, params, want);
      const std::size_t searched = memory.searched;
      cfear::associate(source, keyframes, targets, x, radius_m, params, got, &memory);
      expectSameAssociation(
          got, want,
          ("step " + std::to_string(step_m) + " m, radius " + std::to_string(radius_m) + " m")
              .c_str());
      EXPECT_EQ(memory.searched - searched + memory.remembered - remembered_before,
                source.size() * keyframes.size());
      remembered_before = memory.remembered;
      x += Eigen::Vector3d(step_m * unit(rng), step_m * unit(rng), 0.01 * step_m * unit(rng));
    }
    const double share = static_cast<double>(memory.remembered) /
                         static_cast<double>(memory.remembered + memory.searched);
    std::printf("step %.3f m: %.0f %% of the queries answered from memory\n", step_m, 100 * share);
    // 7 associations, the first always searched: at most 6/7 can be remembered. Moves of
    // centimetres, as between outer iterations, leave most answers standing.
    if (step_m <= 0.05) {
      EXPECT_GT(share, 0.5) << step_m;
    }
  }
}

// A keyframe registered to itself: every feature's nearest is itself, in its own disc, so
// after the first association no query searches; an empty keyframe finds nothing either way.
TEST(AssociationMemory, FeaturesAtTheirOwnPlaceNeedNoSearch) {
  cfear::sim::SimulationParams sp;
  sp.length_m = 200;
  sp.max_scans = 12;
  const cfear::sim::SimulatedSequence sim(sp);
  const std::vector<SurfaceFeature> features = surfacePointsOf(sim, 10);
  const RegistrationParams params;
  const cfear::Keyframe keyframe(features, Se2{}, params);
  const std::vector<cfear::KeyframeView> keyframes = {keyframe.view()};
  const std::vector<const std::vector<cfear::TargetFeature>*> targets = {keyframes[0].targets};
  AssociationMemory memory;
  Association out;
  cfear::associate(features, keyframes, targets, Eigen::Vector3d::Zero(), 4.0, params, out,
                   &memory);
  EXPECT_EQ(memory.searched, features.size());
  cfear::associate(features, keyframes, targets, Eigen::Vector3d::Zero(), 2.0, params, out,
                   &memory);
  // Every query lands on its own feature: none searches again, also where surface points are
  // duplicated (neighbouring cells with the same neighbourhood: the later copy's query has
  // the earlier copy as its nearest, which wins the tie).
  EXPECT_EQ(memory.searched, features.size());
  EXPECT_EQ(memory.remembered, features.size());
  EXPECT_EQ(out.matches.size(), features.size());

  const cfear::Keyframe empty({}, Se2{}, params);
  const std::vector<cfear::KeyframeView> none = {empty.view()};
  const std::vector<const std::vector<cfear::TargetFeature>*> no_targets = {none[0].targets};
  AssociationMemory fresh;
  for (const double radius_m : {4.0, 2.0}) {
    cfear::associate(features, none, no_targets, Eigen::Vector3d::Zero(), radius_m, params, out,
                     &fresh);
    EXPECT_TRUE(out.matches.empty());
  }
  EXPECT_EQ(fresh.remembered, features.size());  // inside the empty 4 m discs
}

// The search's tie rule is the lower index: a query exactly as near to two features gets the
// first. The memory that last answered the second must not keep it then (it did when a
// neighbour as near as its remembered answer counted as farther).
TEST(AssociationMemory, ATieGoesToTheLowerIndexAsInTheSearch) {
  const auto feature = [](double x) {
    SurfaceFeature f;
    f.mean = {x, 0};
    f.normal = Eigen::Vector2d::UnitX();
    f.covariance = 0.05 * Eigen::Matrix2d::Identity();
    f.num_points = 10;
    f.planarity = 1;
    return f;
  };
  const RegistrationParams params;
  const cfear::Keyframe keyframe({feature(1.0), feature(-1.0)}, Se2{}, params);
  const std::vector<cfear::KeyframeView> keyframes = {keyframe.view()};
  const std::vector<const std::vector<cfear::TargetFeature>*> targets = {keyframe.view().targets};
  const std::vector<SurfaceFeature> source = {feature(0.0)};
  AssociationMemory memory;
  for (const double x_m : {-0.5, 0.0}) {  // nearest feature 1, then both at 1 m: feature 0
    const Eigen::Vector3d x(x_m, 0, 0);
    Association want, got;
    cfear::associate(source, keyframes, targets, x, 2.0, params, want);
    cfear::associate(source, keyframes, targets, x, 2.0, params, got, &memory);
    ASSERT_EQ(want.matches.size(), 1u);
    EXPECT_EQ(want.matches[0].target, x_m < 0 ? 1 : 0);
    expectSameAssociation(got, want, x_m < 0 ? "first query" : "the tie");
  }
  EXPECT_EQ(memory.searched + memory.remembered, 2u);
}

}  // namespace
