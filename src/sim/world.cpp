#include "cfear/sim/world.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "cfear/angles.h"
#include "cfear/enum_names.h"
#include "cfear/error.h"

namespace cfear::sim {

const Material& material(MaterialId id) {
  // Peak intensities were set so that filtered points of a simulated Oxford scan have the
  // intensity distribution of the real ones (tests/test_simulator.cpp compares them).
  static const Material kMaterials[] = {
      {110, 0.0, 0.5},  // facade: brick and glass, partly specular
      {116, 0.0, 0.6},  // car: metal, strong and specular
      {118, 0.0, 0.0},  // pole: a cylinder always faces the radar
      {92, 0.3, 0.2},   // fence: open mesh lets some energy through
      {88, 0.55, 0.0},  // vegetation: hedges and bushes are partly transparent
      {108, 0.6, 0.7},  // guard rail: metal, but low: the radar sees over most of it
      {100, 0.0, 0.4},  // tunnel wall: concrete
      {96, 0.1, 0.0},   // tree trunk
      {125, 0.0, 0.8},  // sign: flat metal plate
      {86, 0.85, 0.0},  // clutter: kerbs, bins, bushes, bollards; small and mostly see-through
      {104, 0.5, 0.4},  // concrete barrier: a solid face, but the radar sees over half of it
      {96, 0.5, 0.0},   // rail post: 0.75 m of steel, half hidden behind the rail's beam
  };
  return kMaterials[static_cast<int>(id)];
}

void World::buildIndex(double cell_m) {
  cell_m_ = cell_m;
  Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  auto extent = [&](const Reflector& r, Eigen::Vector2d& mn, Eigen::Vector2d& mx) {
    if (r.shape == Reflector::Shape::kCircle) {
      mn = r.a.array() - r.radius;
      mx = r.a.array() + r.radius;
    } else {
      mn = r.a.cwiseMin(r.b);
      mx = r.a.cwiseMax(r.b);
    }
  };
  for (const auto& r : reflectors_) {
    Eigen::Vector2d mn, mx;
    extent(r, mn, mx);
    lo = lo.cwiseMin(mn);
    hi = hi.cwiseMax(mx);
  }
  if (reflectors_.empty()) lo = hi = Eigen::Vector2d::Zero();
  origin_ = lo.array() - cell_m_;
  nx_ = static_cast<int>((hi.x() - origin_.x()) / cell_m_) + 2;
  ny_ = static_cast<int>((hi.y() - origin_.y()) / cell_m_) + 2;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx_) * ny_);
  for (std::uint32_t i = 0; i < reflectors_.size(); ++i) {
    Eigen::Vector2d mn, mx;
    extent(reflectors_[i], mn, mx);
    const int x0 = static_cast<int>((mn.x() - origin_.x()) / cell_m_),
              x1 = static_cast<int>((mx.x() - origin_.x()) / cell_m_);
    const int y0 = static_cast<int>((mn.y() - origin_.y()) / cell_m_),
              y1 = static_cast<int>((mx.y() - origin_.y()) / cell_m_);
    // Long segments span many cells; register only cells the segment's box covers and that
    // the segment passes near (distance from cell centre below the cell's half diagonal).
    for (int cx = x0; cx <= x1; ++cx)
      for (int cy = y0; cy <= y1; ++cy) {
        if (reflectors_[i].shape == Reflector::Shape::kSegment && (x1 > x0 + 1 || y1 > y0 + 1)) {
          const Eigen::Vector2d c = origin_ + cell_m_ * Eigen::Vector2d(cx + 0.5, cy + 0.5);
          const Eigen::Vector2d e = reflectors_[i].b - reflectors_[i].a;
          const double u = std::clamp((c - reflectors_[i].a).dot(e) / e.squaredNorm(), 0.0, 1.0);
          if ((reflectors_[i].a + u * e - c).norm() > 0.75 * cell_m_) continue;
        }
        cells[static_cast<std::size_t>(cy) * nx_ + cx].push_back(i);
      }
  }
  cell_start_.assign(cells.size() + 1, 0);
  items_.clear();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cell_start_[c] = static_cast<std::uint32_t>(items_.size());
    items_.insert(items_.end(), cells[c].begin(), cells[c].end());
  }
  cell_start_.back() = static_cast<std::uint32_t>(items_.size());
}

namespace {

// Distance along the ray to the reflector, or infinity; fills the incidence cosine.
double intersect(const Reflector& r, const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                 double& cos_inc) {
  if (r.shape == Reflector::Shape::kCircle) {
    const Eigen::Vector2d m = o - r.a;
    const double b = m.dot(d), c = m.squaredNorm() - r.radius * r.radius;
    const double disc = b * b - c;
    if (disc < 0) return INFINITY;
    const double t = -b - std::sqrt(disc);
    if (t <= 0) return INFINITY;
    cos_inc = 1.0;  // a cylinder's normal always faces back along some ray of the beam
    return t;
  }
  const Eigen::Vector2d e = r.b - r.a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-12) return INFINITY;
  const Eigen::Vector2d w = r.a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (t <= 0 || u < 0 || u > 1) return INFINITY;
  cos_inc = std::abs(denom) / e.norm();
  return t;
}

}  // namespace

void World::castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m,
                    const std::vector<Reflector>& dynamic, std::vector<RayHit>& hits) const {
  hits.clear();
  auto consider = [&](const Reflector& r) {
    double cos_inc = 0;
    const double t = intersect(r, origin, dir, cos_inc);
    if (t < max_range_m) hits.push_back({t, cos_inc, r.material});
  };
  for (const auto& r : dynamic) consider(r);
  // Walk the grid cells along the ray (Amanatides-Woo traversal); a reflector spanning
  // several cells may be hit twice, which the dedup below removes.
  const Eigen::Vector2d p = (origin - origin_) / cell_m_;
  int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
  const int step_x = dir.x() >= 0 ? 1 : -1, step_y = dir.y() >= 0 ? 1 : -1;
  const double inv_x = std::abs(dir.x()) > 1e-12 ? 1.0 / std::abs(dir.x()) : INFINITY;
  const double inv_y = std::abs(dir.y()) > 1e-12 ? 1.0 / std::abs(dir.y()) : INFINITY;
  double t_max_x = (step_x > 0 ? (cx + 1 - p.x()) : (p.x() - cx)) * inv_x * cell_m_;
  double t_max_y = (step_y > 0 ? (cy + 1 - p.y()) : (p.y() - cy)) * inv_y * cell_m_;
  const double t_dx = inv_x * cell_m_, t_dy = inv_y * cell_m_;
  double t_cell = 0;
  double nearest_opaque = INFINITY;
  while (t_cell < max_range_m && t_cell < nearest_opaque) {
    if (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
      const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::size_t before = hits.size();
        consider(reflectors_[items_[k]]);
        if (hits.size() > before && material(hits.back().material).penetration == 0.0)
          nearest_opaque = std::min(nearest_opaque, hits.back().range_m);
      }
    }
    if (t_max_x < t_max_y) {
      t_cell = t_max_x;
      t_max_x += t_dx;
      cx += step_x;
    } else {
      t_cell = t_max_y;
      t_max_y += t_dy;
      cy += step_y;
    }
  }
  std::sort(hits.begin(), hits.end(),
            [](const RayHit& a, const RayHit& b) { return a.range_m < b.range_m; });
  hits.erase(std::unique(hits.begin(), hits.end(),
                         [](const RayHit& a, const RayHit& b) {
                           return std::abs(a.range_m - b.range_m) < 1e-9;
                         }),
             hits.end());
  // Occlusion: nothing behind the first opaque surface is seen.
  for (std::size_t i = 0; i < hits.size(); ++i)
    if (material(hits[i].material).penetration == 0.0) {
      hits.resize(i + 1);
      break;
    }
}

namespace {
const char* const kMaterialNames[] = {
    "facade",      "car",        "pole", "fence",   "vegetation",       "guard_rail",
    "tunnel_wall", "tree_trunk", "sign", "clutter", "concrete_barrier", "rail_post"};
}  // namespace

MaterialId materialFromName(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kMaterialNames); ++i)
    if (name == kMaterialNames[i]) return static_cast<MaterialId>(i);
  throw Error("", "unknown material '" + name + "' (expected one of " + materialNames() + ")");
}

std::string materialName(MaterialId id) { return kMaterialNames[static_cast<int>(id)]; }

const char* materialNames() {
  return "facade, car, pole, fence, vegetation, guard_rail, tunnel_wall, tree_trunk, sign, "
         "clutter, concrete_barrier, rail_post";
}

World withoutMaterials(const World& world, const std::vector<MaterialId>& removed,
                       bool keep_traffic) {
  World out;
  for (const Reflector& r : world.reflectors())
    if (std::find(removed.begin(), removed.end(), r.material) == removed.end()) out.add(r);
  if (keep_traffic)
    for (const MovingVehicle& v : world.traffic()) out.addTraffic(v);
  out.buildIndex();
  return out;
}

namespace {
constexpr EnumNames<Scene, 6> kSceneNames{{{Scene::kUrban, "urban"},
                                           {Scene::kSuburban, "suburban"},
                                           {Scene::kHighway, "highway"},
                                           {Scene::kForest, "forest"},
                                           {Scene::kCorridor, "corridor"},
                                           {Scene::kMotorway, "motorway"}}};
}  // namespace

Scene sceneFromName(const std::string& name) {
  if (const auto scene = valueNamed(name, kSceneNames)) return *scene;
  throw Error("", "unknown scene '" + name + "' (expected one of " + sceneNames() + ")");
}

const char* sceneNames() {
  static const std::string names = nameList(kSceneNames, ", ");
  return names.c_str();
}

DriveParams driveParamsFor(Scene scene, double length_m, std::uint32_t seed) {
  DriveParams d;
  d.length_m = length_m;
  d.seed = seed;
  d.straight = scene == Scene::kCorridor;
  if (scene == Scene::kMotorway) {
    // Motorway design: curves of 800-3000 m radius turning 10-40 degrees, straights of
    // 300 m-1.5 km, cruising at 75-100 % of 31 m/s (70 mph), never stopping.
    d.max_speed_mps = 31.0;
    d.min_cruise_fraction = 0.75;
    d.min_turn_radius_m = 800;
    d.turn_radius_span_m = 2200;
    d.min_turn_angle_rad = radiansFromDegrees(10);
    d.turn_angle_span_rad = radiansFromDegrees(30);
    d.min_straight_m = 300;
    d.straight_span_m = 1200;
    d.stops = false;
  }
  return d;
}

std::string sceneName(Scene scene) { return nameOf(scene, kSceneNames, "urban"); }

}  // namespace cfear::sim
