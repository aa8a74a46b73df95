#pragma once
// Beyond CFEAR's surface points, for degenerate scenes: when the matched normals leave one
// direction unconstrained (degeneracy.h; a road between guard rails, where every surface
// point is a piece of rail), the k-strongest points themselves often still fix it: rail posts,
// signs, clutter and vegetation return as small blobs that the grid cells merge into the rail
// or drop. slideAlong() moves the constrained estimate along the unconstrained direction to
// where most of the scan's points land on the keyframe's points, searching a window around
// the guess (no local minimum traps it; posts repeat every few metres, so the window is kept
// narrower than half their period), and keeps yaw and the cross-track position as the surface
// points fixed them.
//
// The keyframe's points are a bitmap in its own frame, each point dilated to a disc of the
// inlier radius (PointOccupancy): a score is then one lookup per point and shift. Points
// that land on the keyframe at both ends of the window and in its middle lie on structure
// extended along the direction (the rails themselves): they cannot tell shifts apart and
// are left out before the search.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/pose.h"

namespace cfear {

struct SlideParams {
  double window_m = 1.5;  // shifts searched: [-window, window] around the start
  double step_m = 0.05;   // between searched shifts
  double inlier_m = 0.3;  // a point lands on the keyframe within this distance of one of its
  double reach_m = 60.0;  // the keyframe's up to reach_m + keyframe_margin_m
  double keyframe_margin_m = 10.0;  // points beyond this range (either scan) are not used
  double cell_m = 0.1;              // the bitmap's resolution
  std::size_t max_points = 2000;    // the scan's points used, evenly thinned
  // The keyframe's points drawn, evenly thinned: half of an Oxford scan's 4,800 costs half
  // and, measured on the simulated highway (seeds 7-9, both P2D presets), loses nothing
  std::size_t max_keyframe_points = 2000;
  int min_gain = 10;  // the best shift must land this many more points than the worst
  // and this fraction more than any shift more than two inlier radii from it
  double min_prominence = 0.3;
  // and the gain must be this share of the informative points at least: the noise bins a
  // featureless tunnel's scans hold give peaks too, but few of their points land on them
  // (0.10-0.21 of them in the simulated tunnel, 0.22-0.36 on the highway: 0.25 gives up a
  // quarter of the highway's slides, at no loss there, to keep the tunnel's heading)
  double min_gain_share = 0.25;
};

// The keyframe's k-strongest points within reach, as a bitmap of cells within inlier_m of one.
class PointOccupancy {
 public:
  void build(const RadarPoints& points, const SlideParams& params);
  bool occupied(double x_m, double y_m) const {
    const double cx = (x_m + reach_m_) * inv_cell_, cy = (y_m + reach_m_) * inv_cell_;
    if (!(cx >= 0 && cy >= 0 && cx < size_ && cy < size_)) return false;  // also NaN
    const std::size_t i = static_cast<std::size_t>(cy) * size_ + static_cast<std::size_t>(cx);
    return (bits_[i >> 6] >> (i & 63)) & 1u;
  }
  bool empty() const { return bits_.empty(); }

 private:
  double reach_m_ = 0, inv_cell_ = 1;
  std::size_t size_ = 0;  // cells per side
  std::vector<std::uint64_t> bits_;
};

struct SlideResult {
  bool found = false;     // a shift that lands clearly more points than the others
  double shift_m = 0;     // along the direction, from the start
  int informative = 0;    // points that were scored (not on structure along the direction)
  int gain = 0;           // points landed at the best shift minus at the worst
  double prominence = 0;  // (best - best of the shifts apart from it) / best
};

// A keyframe's points as slideAlong scores against them: the bitmap, and T_world_keyframe.
struct SlideTarget {
  const PointOccupancy* points;
  Se2 pose;
};

// `start` is T_world_scan (the constrained estimate), `direction` the unconstrained one (unit,
// world frame). The points are scored against every target, the first one (the newest
// keyframe) also deciding which points are informative.
SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params);

}  // namespace cfear
