// The motorway scene, the realistic counterpart of the highway stress test: along 2 km it
// has the elements of a UK dual three-lane motorway at their design spacings, nothing on
// either carriageway, traffic in both, a motorway drive, and it is deterministic for a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "cfear/error.h"
#include "cfear/sim/simulated_sequence.h"

namespace {

using cfear::sim::MaterialId;
using cfear::sim::Reflector;
using cfear::sim::Scene;
using cfear::sim::SimulatedSequence;
using cfear::sim::SimulationParams;

SimulationParams motorwayDrive(double length_m, std::size_t max_scans = 0) {
  SimulationParams p;
  p.scene = Scene::kMotorway;
  p.length_m = length_m;
  p.max_scans = max_scans;
  return p;
}

// Where a point lies relative to the drive: arc length and signed lateral offset (left
// positive) at the nearest path sample. The motorway's curves (radius >= 800 m) make the
// nearest sample's tangent good to millimetres.
struct Station {
  double s_m, lateral_m;
};
class Stations {
 public:
  explicit Stations(const cfear::sim::MotionProfile& profile) {
    double s = 0;
    const auto& samples = profile.samples();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i > 0)
        s += std::hypot(samples[i].x_m - samples[i - 1].x_m, samples[i].y_m - samples[i - 1].y_m);
      if (path_.empty() || s - path_.back().s >= 0.5)
        path_.push_back({s, samples[i].x_m, samples[i].y_m, samples[i].yaw_rad});
    }
  }
  Station of(const Eigen::Vector2d& p) const {
    const Sample* best = &path_.front();
    double best_d2 = INFINITY;
    for (const auto& q : path_) {
      const double d2 = (p - Eigen::Vector2d(q.x, q.y)).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = &q;
      }
    }
    const Eigen::Vector2d t(std::cos(best->yaw), std::sin(best->yaw));
    const Eigen::Vector2d d = p - Eigen::Vector2d(best->x, best->y);
    return {best->s + d.dot(t), t.x() * d.y() - t.y() * d.x()};
  }
  double length_m() const { return path_.back().s; }

 private:
  struct Sample {
    double s, x, y, yaw;
  };
  std::vector<Sample> path_;
};

// Points of a reflector that must keep off the road: a circle's edge towards the road, a
// segment's ends and middle.
std::vector<Eigen::Vector2d> probePoints(const Reflector& r) {
  if (r.shape == Reflector::Shape::kCircle) return {r.a};
  return {r.a, r.b, 0.5 * (r.a + r.b)};
}

class MotorwayWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sim_ = new SimulatedSequence(motorwayDrive(2000, 1)); }
  static void TearDownTestSuite() {
    delete sim_;
    sim_ = nullptr;
  }
  static SimulatedSequence* sim_;
};
SimulatedSequence* MotorwayWorld::sim_ = nullptr;

TEST(MotorwayScene, NameRoundTrips) {
  EXPECT_EQ(cfear::sim::sceneFromName("motorway"), Scene::kMotorway);
  EXPECT_EQ(cfear::sim::sceneName(Scene::kMotorway), "motorway");
  for (const char* name : {"urban", "suburban", "highway", "forest", "corridor", "motorway"})
    EXPECT_EQ(cfear::sim::sceneName(cfear::sim::sceneFromName(name)), name);
  try {
    cfear::sim::sceneFromName("autobahn");
    FAIL() << "unknown scene accepted";
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find("motorway"), std::string::npos) << e.what();
  }
}

// Motorway geometry: no sharp turns (radius >= 800 m), 23-31 m/s, never a stop.
TEST(MotorwayScene, DrivesLikeAMotorway) {
  const auto drive =
      cfear::sim::generateDrive(cfear::sim::driveParamsFor(Scene::kMotorway, 3000, 7));
  const auto& s = drive.samples();
  double min_speed = INFINITY, max_speed = 0, max_curvature = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].t_s - s[i - 1].t_s;
    const double ds = std::hypot(s[i].x_m - s[i - 1].x_m, s[i].y_m - s[i - 1].y_m);
    max_speed = std::max(max_speed, ds / dt);
    if (s[i].t_s > 20) min_speed = std::min(min_speed, ds / dt);  // after the start
    if (ds > 0.05)
      max_curvature = std::max(max_curvature, std::abs(s[i].yaw_rad - s[i - 1].yaw_rad) / ds);
  }
  EXPECT_LE(max_speed, 31.0 + 1e-9);
  EXPECT_GT(min_speed, 22.0);
  EXPECT_LT(max_curvature, 1.0 / 799.0);
  // The other scenes keep the city drive.
  const auto& city = cfear::sim::driveParamsFor(Scene::kHighway, 3000, 7);
  EXPECT_EQ(city.max_speed_mps, 15.0);
  EXPECT_EQ(city.min_turn_radius_m, 8.0);
  EXPECT_TRUE(city.stops);
}

// Nothing stands on our carriageway (lanes and hard shoulder, -6.5 .. +8.8 m) or on the
// opposite one (-10.5 .. -24.75 m), except on the slip roads, which are beyond the verge.
TEST_F(MotorwayWorld, NothingOnEitherCarriageway) {
  const Stations stations(sim_->profile());
  std::size_t checked = 0;
  for (const auto& r : sim_->world().reflectors())
    for (const auto& p : probePoints(r)) {
      const Station st = stations.of(p);
      if (st.s_m < 1 || st.s_m > stations.length_m() - 1) continue;  // beyond the drive's ends
      const double near_edge = st.lateral_m - r.radius, far_edge = st.lateral_m + r.radius;
      EXPECT_FALSE(far_edge > -6.5 && near_edge < 8.8)
          << "on our carriageway at s " << st.s_m << " lateral " << st.lateral_m;
      EXPECT_FALSE(far_edge > -24.75 && near_edge < -10.5)
          << "on the opposite carriageway at s " << st.s_m << " lateral " << st.lateral_m;
      ++checked;
    }
  EXPECT_GT(checked, 5000u);
}

// The elements at their spacings, counted along the 2 km (the world reaches 80 m beyond
// both ends of the drive).
TEST_F(MotorwayWorld, HasTheElementsAtTheirSpacings) {
  const Stations stations(sim_->profile());
  const double length = stations.length_m();
  std::map<std::string, std::size_t> n;
  double barrier_m = 0;
  for (const auto& r : sim_->world().reflectors()) {
    const Station st = stations.of(r.a);
    if (st.s_m < 0 || st.s_m > length) continue;
    const bool circle = r.shape == Reflector::Shape::kCircle;
    const double lateral = st.lateral_m;
    if (r.material == MaterialId::kConcreteBarrier) {
      EXPECT_NEAR(lateral, -7.75, 0.05);
      barrier_m += (r.b - r.a).norm();
    }
    if (circle && r.material == MaterialId::kPole && std::abs(r.radius - 0.1) < 1e-9 &&
        std::abs(lateral + 8.0) < 0.05)
      ++n["lamp column"];
    if (circle && r.material == MaterialId::kPole && std::abs(r.radius - 0.35) < 1e-9)
      ++n["gantry leg"];
    if (circle && r.material == MaterialId::kClutter && r.radius < 0.1) ++n["marker post"];
    if (circle && r.material == MaterialId::kRailPost) ++n["rail post"];
    if (!circle && r.material == MaterialId::kGuardRail) ++n["rail chord"];
    if (circle && r.material == MaterialId::kTunnelWall && std::abs(lateral + 8.0) < 0.05)
      ++n["median pier"];
    if (!circle && r.material == MaterialId::kSign) ++n["sign"];
    if (circle && r.material == MaterialId::kTreeTrunk) ++n["tree"];
    if (!circle && r.material == MaterialId::kFence) ++n["fence chord"];
  }
  for (const auto& [k, v] : n) std::printf("%s: %zu\n", k.c_str(), v);
  // A continuous central barrier.
  EXPECT_GT(barrier_m, 0.99 * length);
  // Lamp columns 36-44 m apart: 2000 / 40 = 50.
  EXPECT_GE(n["lamp column"], 44u);
  EXPECT_LE(n["lamp column"], 57u);
  // Marker posts every 100 m on each verge, less where a slip road takes the verge.
  EXPECT_GE(n["marker post"], 30u);
  EXPECT_LE(n["marker post"], 42u);
  // Gantries 0.6-1.2 km apart over each carriageway, two legs each: 2-4 per carriageway.
  EXPECT_GE(n["gantry leg"], 6u);
  EXPECT_LE(n["gantry leg"], 16u);
  // Overbridges every 0.5-1.5 km plus the junction's: 2-5, three median columns each.
  EXPECT_GE(n["median pier"], 6u);
  EXPECT_LE(n["median pier"], 15u);
  // Verge barriers in runs (not continuous as on the highway), posts 3.2 m apart.
  // (208 at commit: 670 m of the 4 km of verge), fewer than one continuous verge would have.
  EXPECT_GT(n["rail post"], 100u);
  EXPECT_LT(n["rail post"], length / 3.2);
  // Signs: driver location signs every 500 m on both verges, direction signs.
  EXPECT_GE(n["sign"], 6u);
  // Planted verges and a boundary fence on both sides.
  EXPECT_GT(n["tree"], 300u);
  EXPECT_GT(n["fence chord"], 2 * 0.9 * length / 5.0);
}

TEST_F(MotorwayWorld, TrafficInBothCarriageways) {
  const auto& traffic = sim_->world().traffic();
  std::size_t ours = 0, oncoming = 0, lorries = 0;
  for (const auto& v : traffic) {
    EXPECT_GT(std::abs(v.lateral_offset_m), 3.0);  // never in the ego's lane
    if (v.speed_mps > 0) {
      ++ours;
      EXPECT_GE(v.speed_mps, 24.0);
    } else {
      ++oncoming;
      EXPECT_LT(v.lateral_offset_m, -10.5);  // on the opposite carriageway
      EXPECT_LE(v.speed_mps, -24.0);
    }
    lorries += v.length_m > 10;
  }
  // Headways of 60-180 m on 2 lanes of ours and 3 of theirs along 2 km: about 17 a lane.
  EXPECT_GT(ours, 2 * 12u);
  EXPECT_LT(ours, 2 * 30u);
  EXPECT_GT(oncoming, 3 * 12u);
  EXPECT_LT(oncoming, 3 * 30u);
  EXPECT_GT(lorries, 5u);
  // The highway stress test has none of its own.
  SimulationParams highway = motorwayDrive(300, 1);
  highway.scene = Scene::kHighway;
  EXPECT_TRUE(SimulatedSequence(highway).world().traffic().empty());
}

TEST(MotorwayScene, DeterministicForASeed) {
  const SimulatedSequence a(motorwayDrive(600, 12)), b(motorwayDrive(600, 12));
  SimulationParams other = motorwayDrive(600, 12);
  other.seed = 8;
  const SimulatedSequence c(other);
  ASSERT_EQ(a.world().size(), b.world().size());
  for (std::size_t i = 0; i < a.world().size(); ++i) {
    EXPECT_EQ(a.world().reflectors()[i].a, b.world().reflectors()[i].a);
    EXPECT_EQ(a.world().reflectors()[i].b, b.world().reflectors()[i].b);
  }
  EXPECT_EQ(a.world().traffic().size(), b.world().traffic().size());
  EXPECT_EQ(a.read(10).intensity, b.read(10).intensity);
  EXPECT_NE(a.read(10).intensity, c.read(10).intensity);
}

// The traffic is seen: the same drive without it renders different scans, with the same
// ground truth.
TEST(MotorwayScene, TrafficAppearsInTheScans) {
  SimulationParams still = motorwayDrive(400, 20);
  still.radar.scene_traffic = false;
  const SimulatedSequence a(motorwayDrive(400, 20)), b(still);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); i += 4)
    differing += a.read(i).intensity != b.read(i).intensity;
  EXPECT_GT(differing, 0u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ((*a.groundTruth())[i].pose, (*b.groundTruth())[i].pose);
}

// The scene edits of cfear_diagnose: without a material every reflector of it is gone and
// nothing else; a moving start begins at the speed the drive had then, and the simulator
// says which returns lie on traffic.
TEST(MotorwayScene, EditsTakeOutWhatTheyNameAndNothingElse) {
  const SimulatedSequence full(motorwayDrive(600));
  SimulationParams edited = motorwayDrive(600);
  edited.without = {cfear::sim::MaterialId::kTreeTrunk, cfear::sim::MaterialId::kVegetation};
  const SimulatedSequence bare(edited);
  std::map<int, std::size_t> before, after;
  for (const auto& r : full.world().reflectors()) ++before[static_cast<int>(r.material)];
  for (const auto& r : bare.world().reflectors()) ++after[static_cast<int>(r.material)];
  EXPECT_GT(before[static_cast<int>(cfear::sim::MaterialId::kTreeTrunk)], 50u);
  EXPECT_EQ(after.count(static_cast<int>(cfear::sim::MaterialId::kTreeTrunk)), 0u);
  EXPECT_EQ(after.count(static_cast<int>(cfear::sim::MaterialId::kVegetation)), 0u);
  for (const auto& [material, count] : after) EXPECT_EQ(count, before[material]) << material;
  EXPECT_EQ(bare.world().traffic().size(), full.world().traffic().size());
  EXPECT_THROW(cfear::sim::materialFromName("lamp"), cfear::Error);
  EXPECT_EQ(cfear::sim::materialFromName("rail_post"), cfear::sim::MaterialId::kRailPost);
  EXPECT_EQ(cfear::sim::materialName(cfear::sim::MaterialId::kConcreteBarrier), "concrete_barrier");

  SimulationParams moving = motorwayDrive(600);
  moving.skip_s = 20;
  const SimulatedSequence rolling(moving);
  const auto& gt = *rolling.groundTruth();
  const double first_step_m = (gt[1].pose.block<2, 1>(0, 3) - gt[0].pose.block<2, 1>(0, 3)).norm();
  EXPECT_GT(first_step_m, 5.0);                 // over 20 m/s from the first scan on
  EXPECT_EQ(rolling.size() + 80, full.size());  // 20 s fewer
  moving.skip_s = -1;
  EXPECT_THROW(SimulatedSequence{moving}, cfear::Error);

  // Traffic boxes at the time of a scan: a few vehicles within 60 m, not the road.
  std::size_t on = 0;
  const std::int64_t t = full.simulator().scanTimestamp_us(10);
  const cfear::Se2 pose = full.simulator().poseAt(t);
  for (double x = -60; x <= 60; x += 0.5)
    for (double y = -25; y <= 25; y += 0.5)
      on += full.simulator().onVehicle(pose.translation() + Eigen::Vector2d(x, y), t, 0.0);
  EXPECT_GT(on, 0u);
  EXPECT_LT(on, 2000u);
}

}  // namespace
