// Scene generation: what stands beside the road in each scene type, at what distance and
// how often. Every object keeps clear of the driven path (the road), also where the path
// turns or comes back.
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
    for (double s = s0; s < s1; s += 5.0) {
      const double e = std::min(s + 5.0, s1);
      const Eigen::Vector2d a = beside(s, side, lateral), b = beside(e, side, lateral);
      if (clear(a, clearance) && clear(b, clearance) && clear(0.5 * (a + b), clearance))
        world_.add({Reflector::Shape::kSegment, m, a, b, 0});
    }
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
  }
  world.buildIndex();
  return world;
}

}  // namespace cfear::sim
