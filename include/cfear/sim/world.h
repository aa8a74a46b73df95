#pragma once
// The simulated 2-D world: reflectors as line segments (facades, fences, guard rails,
// tunnel walls, car sides) and circles (poles, tree trunks), each with a material, indexed
// in a uniform grid so a ray meets only the cells it crosses.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/sim/motion_profile.h"

namespace cfear::sim {

// How a surface returns radar energy. Intensities are in the sensor's 8-bit log scale
// (about 0.5 dB per unit), as Navtech radars report them.
struct Material {
  double peak_intensity;  // return of a head-on hit at 10 m
  double penetration;     // fraction of rays passing through (vegetation), 0 = opaque
  double specular;        // 0 = diffuse (cos-like falloff), 1 = mirror-like (sharp falloff)
};

enum class MaterialId : std::uint8_t {
  kFacade,
  kCar,
  kPole,
  kFence,
  kVegetation,
  kGuardRail,
  kTunnelWall,
  kTreeTrunk,
  kSign,
  kClutter
};
const Material& material(MaterialId id);

struct Reflector {
  enum class Shape : std::uint8_t { kSegment, kCircle } shape;
  MaterialId material;
  Eigen::Vector2d a;  // segment start, or circle centre
  Eigen::Vector2d b;  // segment end (unused for circles)
  double radius = 0;  // circles
};

struct RayHit {
  double range_m;
  double cos_incidence;  // |cos| of the angle between ray and surface normal
  MaterialId material;
};

// A moving vehicle: a box driving along the profile of its own lane.
struct MovingVehicle {
  double lateral_offset_m;    // from the ego path
  double start_s, speed_mps;  // arc length along the ego path at t = 0, its speed
};

class World {
 public:
  void add(const Reflector& r) { reflectors_.push_back(r); }
  void buildIndex(double cell_m = 8.0);
  // All hits along the ray up to max_range, nearest first, stopping at the first opaque one;
  // reflectors of `dynamic` (moving vehicles at this instant) are tested too.
  void castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m,
               const std::vector<Reflector>& dynamic, std::vector<RayHit>& hits) const;
  std::size_t size() const { return reflectors_.size(); }
  const std::vector<Reflector>& reflectors() const { return reflectors_; }

 private:
  std::vector<Reflector> reflectors_;
  double cell_m_ = 8.0;
  Eigen::Vector2d origin_{0, 0};
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t>
      cell_start_;  // CSR layout: cell c owns items[cell_start_[c], cell_start_[c+1])
  std::vector<std::uint32_t> items_;
};

enum class Scene { kUrban, kSuburban, kHighway, kForest, kCorridor };
Scene sceneFromName(const std::string& name);  // throws cfear::Error for unknown names
std::string sceneName(Scene scene);

// Builds the world around the drive: objects placed beside the path at the distances the
// scene type has (facades 6-15 m in a city, guard rails at 6 m on a highway ...), never on
// the road itself, deterministic for a seed.
World buildWorld(Scene scene, const MotionProfile& path, std::uint32_t seed);

}  // namespace cfear::sim
