// Scene generation: what stands beside the road in each scene type, at what distance and
// how often. Every object keeps clear of the driven path (the road), also where the path
// turns or comes back.
#include <algorithm>
#include <cmath>
#include <random>

#include "cfear/sim/path_index.h"
#include "cfear/sim/world.h"

namespace cfear::sim {

namespace {

class Placer {
 public:
  Placer(World& world, const PathIndex& path, std::uint32_t seed)
      : world_(world), path_(path), rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool chance(double p) { return uniform(0, 1) < p; }

  // A point `lateral` metres to the left (side +1) or right (side -1) of the path at s.
  Eigen::Vector2d beside(double s, int side, double lateral) const {
    const Se2 p = path_.at(s);
    return {p.x_m - side * lateral * std::sin(p.yaw_rad),
            p.y_m + side * lateral * std::cos(p.yaw_rad)};
  }
  bool clear(const Eigen::Vector2d& p, double clearance) const {
    return path_.distanceToPath(p, clearance + 1.0) >= clearance;
  }
  // A wall-like run from s0 to s1 at a lateral distance, as chords of at most 5 m so it
  // follows curves.
  void run(double s0, double s1, int side, double lateral, MaterialId m, double clearance) {
    runAlong(
        s0, s1, side, [lateral](double) { return lateral; }, m, clearance);
  }
  // The same with a lateral distance that changes along the road (a slip road's edge).
  template <class LateralAt>
  void runAlong(double s0, double s1, int side, LateralAt lateral, MaterialId m, double clearance) {
    for (double s = s0; s < s1; s += 5.0) {
      const double e = std::min(s + 5.0, s1);
      const Eigen::Vector2d a = beside(s, side, lateral(s)), b = beside(e, side, lateral(e));
      if (clear(a, clearance) && clear(b, clearance) && clear(0.5 * (a + b), clearance))
        world_.add({Reflector::Shape::kSegment, m, a, b, 0});
    }
  }
  // A plate or wall across the road's direction at s, from lateral lat0 to lat1 (a sign
  // facing the traffic, a bridge's wing wall).
  void across(double s, int side, double lat0, double lat1, MaterialId m, double clearance) {
    const Eigen::Vector2d a = beside(s, side, lat0), b = beside(s, side, lat1);
    if (clear(a, clearance) && clear(b, clearance))
      world_.add({Reflector::Shape::kSegment, m, a, b, 0});
  }
  // A rectangle (building, car) with its near edge at `lateral`, `length` along the road.
  void box(double s, int side, double lateral, double length, double depth, MaterialId m,
           double clearance) {
    const Se2 p = path_.at(s);
    const Eigen::Vector2d t(std::cos(p.yaw_rad), std::sin(p.yaw_rad)),
        n(-std::sin(p.yaw_rad), std::cos(p.yaw_rad));
    const Eigen::Vector2d c0 = beside(s, side, lateral);
    const Eigen::Vector2d c[4] = {c0, c0 + length * t, c0 + length * t + side * depth * n,
                                  c0 + side * depth * n};
    for (const auto& q : c)
      if (!clear(q, clearance)) return;
    for (int i = 0; i < 4; ++i)
      world_.add({Reflector::Shape::kSegment, m, c[i], c[(i + 1) % 4], 0});
  }
  void circle(const Eigen::Vector2d& centre, double radius, MaterialId m, double clearance) {
    if (clear(centre, clearance + radius))
      world_.add({Reflector::Shape::kCircle, m, centre, centre, radius});
  }
  void tree(double s, int side, double lateral, double clearance) {
    const Eigen::Vector2d c = beside(s, side, lateral);
    const double crown = uniform(1.2, 2.5);
    if (!clear(c, clearance + crown)) return;
    world_.add({Reflector::Shape::kCircle, MaterialId::kVegetation, c, c, crown});
    world_.add({Reflector::Shape::kCircle, MaterialId::kTreeTrunk, c, c, uniform(0.15, 0.35)});
  }

 private:
  World& world_;
  const PathIndex& path_;
  std::mt19937 rng_;
};

// Small scatterers everywhere off the road: what makes a real scan's background busy.
void clutter(Placer& p, double length, double spacing_m, double max_lateral_m) {
  for (int side : {-1, 1})
    for (double s = -40; s < length + 40; s += p.uniform(0.3, 1.7) * spacing_m)
      p.circle(p.beside(s, side, 2.8 + (max_lateral_m - 2.8) * std::pow(p.uniform(0, 1), 1.3)),
               p.uniform(0.2, 0.6), MaterialId::kClutter, 2.6);
}

void urban(Placer& p, double length) {
  clutter(p, length, 2.0, 70);
  for (int side : {-1, 1}) {
    for (double s = -40; s < length + 40; s += p.uniform(10, 35))  // second row of buildings
      if (p.chance(0.6))
        p.run(s, s + p.uniform(8, 25), side, p.uniform(22, 45), MaterialId::kFacade, 15.0);
    for (double s = -40; s < length + 40;) {  // a street of facades with gaps
      const double w = p.uniform(8, 30);
      const double d = p.uniform(7, 14);
      if (p.chance(0.85)) p.run(s, s + w, side, d, MaterialId::kFacade, 5.0);
      if (p.chance(0.3))
        p.box(s + 2, side, d + 0.5, std::min(6.0, w - 3), 2.0, MaterialId::kFacade,
              5.0);  // porch, bay
      s += w + p.uniform(2, 7);
    }
    for (double s = -30; s < length + 30; s += p.uniform(5.5, 14))  // parked cars
      if (p.chance(0.4)) p.box(s, side, p.uniform(2.8, 3.6), 4.5, 1.8, MaterialId::kCar, 2.4);
    for (double s = -30; s < length + 30; s += p.uniform(12, 28))
      p.circle(p.beside(s, side, p.uniform(4.5, 6.0)), 0.12, MaterialId::kPole, 3.0);
    for (double s = -30; s < length + 30; s += p.uniform(20, 60)) {
      if (p.chance(0.4)) p.tree(s, side, p.uniform(5, 9), 3.5);
      if (p.chance(0.15))
        p.run(s, s + p.uniform(5, 20), side, p.uniform(5, 6.5), MaterialId::kFence, 4.0);
    }
  }
}

void suburban(Placer& p, double length) {
  clutter(p, length, 2.5, 60);
  for (int side : {-1, 1}) {
    for (double s = -40; s < length + 40; s += p.uniform(18, 40))  // detached houses
      if (p.chance(0.8))
        p.box(s, side, p.uniform(12, 22), p.uniform(8, 14), p.uniform(8, 12), MaterialId::kFacade,
              8.0);
    for (double s = -40; s < length + 40; s += p.uniform(10, 30)) {
      if (p.chance(0.5))
        p.run(s, s + p.uniform(6, 18), side, p.uniform(5, 7), MaterialId::kVegetation,
              4.0);  // hedges
      else if (p.chance(0.4))
        p.run(s, s + p.uniform(6, 18), side, p.uniform(5, 7), MaterialId::kFence, 4.0);
    }
    for (double s = -30; s < length + 30; s += p.uniform(8, 25))
      p.tree(s, side, p.uniform(6, 12), 4.0);
    for (double s = -30; s < length + 30; s += p.uniform(15, 40))
      if (p.chance(0.3)) p.box(s, side, p.uniform(2.8, 3.6), 4.5, 1.8, MaterialId::kCar, 2.4);
    for (double s = -30; s < length + 30; s += p.uniform(30, 50))
      p.circle(p.beside(s, side, p.uniform(4.5, 6.0)), 0.12, MaterialId::kPole, 3.0);
  }
}

void highway(Placer& p, double length) {
  clutter(p, length, 6.0, 80);
  for (int side : {-1, 1}) {
    p.run(-60, length + 60, side, 6.5, MaterialId::kGuardRail, 5.0);
    for (double s = -60; s < length + 60; s += 4.0)  // guard rail posts every 4 m
      p.circle(p.beside(s, side, 6.7), 0.08, MaterialId::kPole, 5.0);
    for (double s = -60; s < length + 60; s += p.uniform(60, 160)) {  // signs and gantries
      const Eigen::Vector2d c = p.beside(s, side, p.uniform(8, 12));
      const Eigen::Vector2d d = p.beside(s + 0.3, side, p.uniform(9, 13)) - c;
      p.circle(c, 0.15, MaterialId::kPole, 6.0);
      if (p.chance(0.6)) p.run(s, s + 0.5, side, 8.5, MaterialId::kSign, 6.0);
      (void)d;
    }
    for (double s = -60; s < length + 60; s += p.uniform(20, 80))  // vegetation far off
      if (p.chance(0.5))
        p.run(s, s + p.uniform(10, 40), side, p.uniform(25, 60), MaterialId::kVegetation, 15.0);
  }
}

void forest(Placer& p, double length) {
  clutter(p, length, 2.0, 40);
  for (int side : {-1, 1})
    for (double s = -60; s < length + 60; s += p.uniform(0.8, 2.5)) {
      const double lateral =
          3.5 + 60 * std::pow(p.uniform(0, 1), 1.5);  // denser near the track edge
      p.circle(p.beside(s, side, lateral), p.uniform(0.15, 0.5), MaterialId::kTreeTrunk, 3.0);
      if (p.chance(0.1))
        p.run(s, s + p.uniform(3, 10), side, p.uniform(4, 15), MaterialId::kVegetation, 3.0);
    }
}

void corridor(Placer& p, double length) {
  // A smooth tunnel: two walls, nothing else. Along the track every scan looks the same,
  // which is the degenerate case for scan matching.
  for (int side : {-1, 1}) p.run(-80, length + 80, side, 4.0, MaterialId::kTunnelWall, 3.0);
}

// A dual three-lane motorway as a roof-mounted radar sees it, UK layout (traffic on the left;
// left is side +1). The ego drives the middle lane; lateral distances are from its centre:
//   +3.65 lane 1, +5.5..+8.8 hard shoulder, +9.6 verge barrier (where there is one),
//   +10..+40 verge, embankment or cutting slope, trees, boundary fence;
//   -3.65 lane 3, -6.5..-9.5 central reservation (concrete barrier at -7.75, lamp columns,
//   gantry legs and bridge piers at -8.0), -12.3/-15.95/-19.6 the opposite lanes,
//   -24.75 their hard shoulder edge, beyond it their verge.
// Spacings are those of UK practice: marker posts every 100 m, driver location signs every
// 500 m, lamp columns 36-44 m apart, signal gantries 0.6-1.2 km apart, an overbridge every
// 0.5-1.5 km, a junction (exit, its bridge, entry) every 3-6 km with advance direction signs
// 1 mile and half a mile before the exit; rail posts every 3.2 m.
namespace mw {
constexpr double kLane = 3.65;
constexpr double kShoulderEdge = 8.8;   // far edge of the hard shoulder
constexpr double kVergeRail = 9.6;      // the verge barrier's face
constexpr double kBarrier = 7.75;       // the central barrier's face (side -1)
constexpr double kMedian = 8.0;         // lamp columns, gantry legs, piers (side -1)
constexpr double kFarRoadEdge = 24.75;  // the opposite hard shoulder's far edge (side -1)
constexpr double kFarRail = 25.5;       // the opposite verge barrier (side -1)
constexpr double kClearance = 5.0;      // nothing closer to the ego lane's centre
constexpr double kSlipRadius = 900;     // a slip road diverges on this radius
constexpr double kSlipLength = 400;     // from the taper to where it leaves the verge
}  // namespace mw

// How far a junction's slip roads have moved out from the verge line at s, for the junction
// at j: the exit leaves on a kSlipRadius curve over [j, j + 400], the entry comes back the
// same way over [j + 600, j + 1000] (on the opposite carriageway, the traffic of which goes
// the other way, its entry and exit are at the same places); between them both are far out.
double slipOffset(double s, double j) {
  if (s <= j || s >= j + 1000) return 0;
  const double d = std::min({s - j, j + 1000 - s, mw::kSlipLength});
  return d * d / (2 * mw::kSlipRadius);
}

void motorway(Placer& p, World& world, double length) {
  using namespace mw;
  const int near = 1, far = -1;
  // Junctions: exit at j, its overbridge 500 m on, entry merging back by j + 1000 m.
  std::vector<double> junctions;
  for (double j = p.uniform(200, 700); j < length + 200; j += p.uniform(3000, 6000))
    junctions.push_back(j);
  auto slip = [&](double s) {
    double off = 0;
    for (double j : junctions) off = std::max(off, slipOffset(s, j));
    return off;
  };
  // The verge line of a side (where its barrier stands).
  auto verge = [](int side) { return side > 0 ? kVergeRail : kFarRail; };
  // Is (s, lateral) on a slip road: within the 7 m of carriageway inside its outer edge?
  auto onSlip = [&](double s, int side, double lateral) {
    const double off = slip(s);
    const double outer = verge(side) + off;
    return off > 0 && lateral > outer - 7.0 - 1.5 && lateral < outer + 1.5;
  };

  // The central reservation: a continuous concrete step barrier, lamp columns in it.
  p.run(-80, length + 80, far, kBarrier, MaterialId::kConcreteBarrier, kClearance);
  for (double s = -80; s < length + 80; s += p.uniform(36, 44))
    p.circle(p.beside(s, far, kMedian), 0.1, MaterialId::kPole, kClearance);

  // The nearside verge barrier: in runs (UK verges have one at embankments and hazards, not
  // everywhere), on posts every 3.2 m half hidden behind its beam. The opposite verge alike.
  for (int side : {near, far}) {
    const double rail = side == near ? kVergeRail : kFarRail;
    for (double s = -80; s < length + 80;) {
      const double len = p.uniform(150, 600);
      if (p.chance(0.55)) {
        for (double q = s; q < s + len; q += 5.0)
          if (!onSlip(q, side, rail) && !onSlip(q + 5, side, rail))
            p.run(q, std::min(q + 5.0, s + len), side, rail, MaterialId::kGuardRail, kClearance);
        for (double post = s; post < s + len; post += 3.2)
          if (!onSlip(post, side, rail))
            p.circle(p.beside(post, side, rail + 0.2), 0.06, MaterialId::kRailPost, kClearance);
      }
      s += len + p.uniform(50, 300);
    }
  }

  // Marker posts every 100 m and driver location signs every 500 m, on both verges.
  for (int side : {near, far}) {
    const double edge = side == near ? kShoulderEdge : kFarRoadEdge;
    for (double s = 0; s < length + 80; s += 100) {
      if (onSlip(s, side, edge + 1.5)) continue;
      p.circle(p.beside(s, side, edge + 1.5), 0.08, MaterialId::kClutter, kClearance);
      if (std::fmod(s, 500.0) == 0)
        p.across(s + 2, side, edge + 1.8, edge + 2.6, MaterialId::kSign, kClearance);
    }
  }

  // Signal gantries over each carriageway: a leg on the verge, one in the central
  // reservation (the beam overhead is above the radar's beam).
  for (double s = p.uniform(100, 600); s < length + 80; s += p.uniform(600, 1200)) {
    if (!onSlip(s, near, kVergeRail + 1.0))
      p.circle(p.beside(s, near, kVergeRail + 1.0), 0.35, MaterialId::kPole, kClearance);
    p.circle(p.beside(s, far, kMedian), 0.35, MaterialId::kPole, kClearance);
  }
  for (double s = p.uniform(100, 600); s < length + 80; s += p.uniform(600, 1200)) {
    p.circle(p.beside(s, far, kMedian), 0.35, MaterialId::kPole, kClearance);
    if (!onSlip(s, far, kFarRail + 1.0))
      p.circle(p.beside(s, far, kFarRail + 1.0), 0.35, MaterialId::kPole, kClearance);
  }

  // Overbridges: a deck 10-16 m wide over both carriageways; under it full-height concrete
  // abutments with wing walls, or (spill-through) columns in front of an earth slope, and a
  // row of columns in the central reservation.
  std::vector<double> bridges;
  for (double j : junctions) bridges.push_back(j + 500);
  for (double s = p.uniform(100, 900); s < length + 80; s += p.uniform(500, 1500))
    if (std::none_of(bridges.begin(), bridges.end(),
                     [s](double b) { return std::abs(b - s) < 200; }))
      bridges.push_back(s);
  for (double b : bridges) {
    const double deck = p.uniform(10, 16);
    for (double q = b; q <= b + deck; q += deck / 2)
      p.circle(p.beside(q, far, kMedian), 0.45, MaterialId::kTunnelWall, kClearance);
    const bool walls = p.chance(0.5);
    for (int side : {near, far}) {
      const double face = side == near ? p.uniform(12, 15) : kFarRoadEdge + p.uniform(3, 5);
      if (walls) {
        p.run(b, b + deck, side, face, MaterialId::kTunnelWall, kClearance);
        p.across(b, side, face, face + 8, MaterialId::kTunnelWall, kClearance);  // wing walls
        p.across(b + deck, side, face, face + 8, MaterialId::kTunnelWall, kClearance);
      } else {
        for (double q = b; q <= b + deck; q += deck / 2)
          p.circle(p.beside(q, side, face), 0.45, MaterialId::kTunnelWall, kClearance);
        p.run(b - 5, b + deck + 5, side, face + 6, MaterialId::kVegetation, kClearance);
      }
    }
  }

  // Junctions: each slip road's barriers, on its outer edge and (from the nose, where it has
  // parted from the main carriageway) on its inner edge; advance direction signs (two legs,
  // a 4 m plate facing the traffic) 1 mile, half a mile and 300 m before the exit.
  for (double j : junctions) {
    for (int side : {near, far}) {
      const auto outer = [&](double s) { return verge(side) + slip(s); };
      const auto inner = [&](double s) { return verge(side) + slip(s) - 7.0; };
      p.runAlong(j, j + 1000, side, outer, MaterialId::kGuardRail, kClearance);
      for (double q = j; q < j + 1000; q += 5.0)
        if (inner(q) > verge(side) + 1.0 && inner(q + 5) > verge(side) + 1.0)
          p.runAlong(q, q + 5, side, inner, MaterialId::kGuardRail, kClearance);
    }
    for (double d : {1609.0, 805.0, 300.0})
      for (int side : {near, far}) {
        // Ours before the exit; the opposite carriageway's before its exit, which is at our
        // entry (its traffic comes the other way).
        const double s = side == near ? j - d : j + 1000 + d;
        p.circle(p.beside(s, side, verge(side) + 1.5), 0.15, MaterialId::kPole, kClearance);
        p.circle(p.beside(s, side, verge(side) + 5.5), 0.15, MaterialId::kPole, kClearance);
        p.across(s + 0.3, side, verge(side) + 1.5, verge(side) + 5.5, MaterialId::kSign,
                 kClearance);
      }
  }

  // Beyond the verges: cutting slopes, embankments (the radar looks over them into trees
  // below) and level stretches, in 200-600 m stretches; trees and shrubs, a boundary fence
  // 20-45 m out, noise barriers where the motorway passes houses.
  for (int side : {near, far}) {
    const double base = side == near ? kVergeRail + 2.5 : kFarRail + 2.5;
    for (double s = -80; s < length + 80;) {
      const double len = p.uniform(200, 600);
      const double kind = p.uniform(0, 1);
      const double fence = base + p.uniform(12, 30);
      // The planted belts of the soft estate: a tree or a shrub every 3-8 m.
      for (double q = s; q < s + len; q += p.uniform(3, 8)) {
        double lateral = kind < 0.35  ? base + p.uniform(3, 10)   // cutting slope
                         : kind < 0.7 ? base + p.uniform(15, 35)  // below an embankment
                                      : base + p.uniform(5, 25);  // level
        if (onSlip(q, side, lateral)) lateral += slip(q) + 3.0;   // beyond the slip road
        if (p.chance(0.6))
          p.tree(q, side, lateral, kClearance);
        else if (p.chance(0.5))
          p.run(q, q + p.uniform(3, 12), side, lateral, MaterialId::kVegetation, kClearance);
      }
      // The boundary fence goes round the slip roads.
      p.runAlong(
          s, s + len, side, [&](double q) { return fence + slip(q); }, MaterialId::kFence,
          kClearance);
      s += len;
    }
    for (double s = p.uniform(0, 1000); s < length + 80; s += p.uniform(1500, 3000)) {
      const double len = p.uniform(300, 800);
      for (double q = s; q < s + len; q += 5.0)
        if (!onSlip(q, side, base) && !onSlip(q + 5, side, base))
          p.run(q, std::min(q + 5.0, s + len), side, base, MaterialId::kTunnelWall, kClearance);
    }
  }

  // Sparse scatter on the verges (litter bins do not exist here; drainage, cabinets, bushes).
  for (int side : {near, far})
    for (double s = -80; s < length + 80; s += p.uniform(4, 14)) {
      const double lateral =
          (side == near ? kVergeRail + 0.5 : kFarRail + 0.5) + 50 * std::pow(p.uniform(0, 1), 1.5);
      if (onSlip(s, side, lateral)) continue;
      p.circle(p.beside(s, side, lateral), p.uniform(0.2, 0.6), MaterialId::kClutter, kClearance);
    }

  // Traffic: lanes 1 and 3 of our carriageway (lane 1 slower and a third lorries), the three
  // lanes of the opposite one; headways of 60-180 m (about 800 vehicles an hour a lane).
  struct Lane {
    double lateral, v_lo, v_hi, lorries;
  };
  const Lane lanes[] = {{kLane, 24, 27, 0.35},
                        {-kLane, 29, 34, 0.0},
                        {-12.3, -27, -24, 0.35},
                        {-15.95, -31, -27, 0.1},
                        {-19.6, -34, -29, 0.0}};
  for (const Lane& l : lanes)
    for (double s = p.uniform(0, 120); s < length; s += p.uniform(60, 180)) {
      MovingVehicle v{l.lateral, s, p.uniform(l.v_lo, l.v_hi)};
      if (p.chance(l.lorries)) {
        v.length_m = 16.5;
        v.width_m = 2.55;
      }
      world.addTraffic(v);
    }
}

}  // namespace

World buildWorld(Scene scene, const MotionProfile& profile, std::uint32_t seed) {
  World world;
  const PathIndex path(profile);
  Placer placer(world, path, seed * 2654435761u + 1u);
  const double length = path.length_m();
  switch (scene) {
    case Scene::kUrban:
      urban(placer, length);
      break;
    case Scene::kSuburban:
      suburban(placer, length);
      break;
    case Scene::kHighway:
      highway(placer, length);
      break;
    case Scene::kForest:
      forest(placer, length);
      break;
    case Scene::kCorridor:
      corridor(placer, length);
      break;
    case Scene::kMotorway:
      motorway(placer, world, length);
      break;
  }
  world.buildIndex();
  return world;
}

}  // namespace cfear::sim
