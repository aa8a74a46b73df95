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
  kClutter,
  kConcreteBarrier,  // a motorway's central-reservation step barrier, 0.9 m high
  kRailPost          // a guard rail's post, short and mostly behind the rail's beam
};
const Material& material(MaterialId id);
// "facade", "car", "pole", "fence", "vegetation", "guard_rail", "tunnel_wall", "tree_trunk",
// "sign", "clutter", "concrete_barrier", "rail_post": for scene edits; throws cfear::Error
// for unknown names.
MaterialId materialFromName(const std::string& name);
std::string materialName(MaterialId id);
const char* materialNames();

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
  double lateral_offset_m;    // from the ego path (left positive)
  double start_s, speed_mps;  // arc length along the ego path at t = 0, its speed (< 0: oncoming)
  double length_m = 4.5, width_m = 1.8;  // a car; a lorry is about 16.5 x 2.55
};

class World {
 public:
  void add(const Reflector& r) { reflectors_.push_back(r); }
  // Traffic that belongs to the scene (a motorway's lanes); the simulator moves it.
  void addTraffic(const MovingVehicle& v) { traffic_.push_back(v); }
  void buildIndex(double cell_m = 8.0);
  // All hits along the ray up to max_range, nearest first, stopping at the first opaque one;
  // reflectors of `dynamic` (moving vehicles at this instant) are tested too.
  void castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m,
               const std::vector<Reflector>& dynamic, std::vector<RayHit>& hits) const;
  std::size_t size() const { return reflectors_.size(); }
  const std::vector<Reflector>& reflectors() const { return reflectors_; }
  const std::vector<MovingVehicle>& traffic() const { return traffic_; }

 private:
  std::vector<Reflector> reflectors_;
  std::vector<MovingVehicle> traffic_;
  double cell_m_ = 8.0;
  Eigen::Vector2d origin_{0, 0};
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t>
      cell_start_;  // CSR layout: cell c owns items[cell_start_[c], cell_start_[c+1])
  std::vector<std::uint32_t> items_;
};

// kHighway is the stress test (two continuous guard rails with a 4 m lattice of bright posts,
// little else); kMotorway is a realistic dual three-lane motorway (central reservation,
// lamp columns, gantries, bridges, junction, verges, embankments, traffic in both
// carriageways), driven on motorway curves and speeds.
enum class Scene { kUrban, kSuburban, kHighway, kForest, kCorridor, kMotorway };
Scene sceneFromName(const std::string& name);  // throws cfear::Error for unknown names
std::string sceneName(Scene scene);
// "urban, suburban, highway, forest, corridor, motorway": for help texts and errors.
const char* sceneNames();

// The drive each scene is generated with (without a real route): the city drive (turns of
// radius 8-60 m, stops, up to 15 m/s) for most, straight for the corridor, and motorway
// curves (radius 800-3000 m) at 23-31 m/s without stops for the motorway.
DriveParams driveParamsFor(Scene scene, double length_m, std::uint32_t seed);

// The world without the reflectors of the `removed` materials, and without its traffic unless
// `keep_traffic`: what each part of a scene does to the odometry (cfear_diagnose).
World withoutMaterials(const World& world, const std::vector<MaterialId>& removed,
                       bool keep_traffic);

// Builds the world around the drive: objects placed beside the path at the distances the
// scene type has (facades 6-15 m in a city, guard rails at 6 m on a highway ...), never on
// the road itself, deterministic for a seed.
World buildWorld(Scene scene, const MotionProfile& path, std::uint32_t seed);

}  // namespace cfear::sim
