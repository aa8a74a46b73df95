#pragma once
// Beyond CFEAR's surface points, for degenerate scenes: when the matched normals leave one
// direction unconstrained (degeneracy.h; a road between barriers, where every surface point
// is a piece of barrier), the radar's point returns often still fix it: trees, fence posts,
// bridge ends, signs and clutter beyond the barriers. slideAlong() moves the constrained
// estimate along the unconstrained direction to where most of the scan's points land on the
// recent keyframes' points, searching a window around the start (no local minimum traps it;
// posts repeat every few metres, so the window is kept narrower than half their period), and
// keeps yaw and the cross-track position as the surface points fixed them.
//
// Each keyframe's points are a graded field in its own frame (PointField): a cell holds how
// many of the rings around its nearest point contain it, so a point landing 0.1 m from a
// keyframe point scores more than one landing 0.4 m off and the score is smooth in the shift.
// A score is one lookup per point, shift and keyframe.
//
// Points on structure extended along the direction (the barriers themselves) cannot tell
// shifts apart, and worse: a radar samples a barrier at its azimuths, so that far along the
// road its points lie a metre or more apart at places fixed to the sensor, and they land on
// the keyframe's best where the scan has not moved from the keyframe (measured on the
// simulated motorway: a stuck estimate 27 m behind the truth slid to itself with prominence
// 0.29). They are left out: the scan's points whose band across the direction (line_band_m
// wide) holds points in at least min_line_cells of the cells of line_cell_m along it, and those
// of the bands beside, and points that land on the newest keyframe at both ends of the
// window and in its middle.
//
// Static structure lands at the same shift on every keyframe; a car beside the sensor lands
// on each at another shift (it moved between them), so the score summed over keyframes of
// different ages favours the static world.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/pose.h"

namespace cfear {

struct SlideParams {
  double window_m = 1.5;     // shifts searched: [-window, window] around the start
  double step_m = 0.05;      // between searched shifts
  double ring_m = 0.15;      // the field's rings: a point scores 3, 2, 1 within 1, 2, 3 rings
  double min_range_m = 5.0;  // the scan's points used lie within [min_range_m, reach_m]:
  double reach_m = 50.0;     // nearer is mostly noise, farther too sparse to place
  double keyframe_margin_m = 10.0;         // the keyframe's points up to reach_m + this are drawn
  double cell_m = 0.1;                     // the field's resolution
  std::size_t max_points = 2000;           // the scan's points used, evenly thinned
  std::size_t max_keyframe_points = 4000;  // the keyframe's points drawn, evenly thinned
  double line_band_m = 0.25;  // structure along the direction: bands this wide across it
  double line_cell_m = 2.0;   // cut into cells this long along it
  int min_line_cells = 6;     // a band with points in this many cells is a line
  // The best shift must score this fraction more than any shift more than four rings from it
  double min_prominence = 0.1;
  // and more than the worst shift by this share of the most the informative points could
  // score (3 per point and keyframe): a featureless tunnel's noise returns give peaks too,
  // but few of their points land on them
  double min_gain_share = 0.03;
};

// A keyframe's points within reach, as a field of 0..3 per cell: the number of rings
// (ring_m, 2 ring_m, 3 ring_m) around the nearest point that contain the cell's centre.
class PointField {
 public:
  void build(const RadarPoints& points, const SlideParams& params);
  int value(double x_m, double y_m) const {
    const double cx = (x_m + reach_m_) * inv_cell_, cy = (y_m + reach_m_) * inv_cell_;
    if (!(cx >= 0 && cy >= 0 && cx < size_ && cy < size_)) return 0;  // also NaN
    return cells_[static_cast<std::size_t>(cy) * size_ + static_cast<std::size_t>(cx)];
  }
  bool empty() const { return cells_.empty(); }
  // For scoring many shifts of a point at once (slideAlong): cell (ix, iy) of the field is
  // cells()[iy * side() + ix], the cell of a point at (x, y) is ((x, y) + reach_m) / cell_m.
  const std::uint8_t* cells() const { return cells_.data(); }
  std::size_t side() const { return size_; }
  double reach_m() const { return reach_m_; }
  double cellsPerMetre() const { return inv_cell_; }

 private:
  double reach_m_ = 0, inv_cell_ = 1;
  std::size_t size_ = 0;  // cells per side
  std::vector<std::uint8_t> cells_;
  // The disc of cells painted around a point, each with its level, for `disc_ring_m_`.
  struct Offset {
    long dx, dy, linear;  // linear = dy * size_ + dx
    std::uint8_t level;
  };
  std::vector<Offset> disc_;
  double disc_ring_m_ = 0, disc_cell_m_ = 0;
};

struct SlideResult {
  bool found = false;     // a shift that lands clearly more points than the others
  double shift_m = 0;     // along the direction, from the start
  int informative = 0;    // points that were scored (not on structure along the direction)
  double gain = 0;        // (best - worst score) / the most the informative points could score
  double prominence = 0;  // (best - best of the shifts apart from it) / best
};

// A keyframe's points as slideAlong scores against them: the field, and T_world_keyframe.
struct SlideTarget {
  const PointField* points;
  Se2 pose;
};

// The buffers of one slide, kept by a caller that slides scan after scan (CfearMatcher), so
// that a weak scan allocates nothing once warm.
struct SlideScratch {
  struct Frame {
    Eigen::Matrix2d R;
    Eigen::Vector2d t, u;
  };
  std::vector<Frame> frames;
  std::vector<Eigen::Vector2d> informative;
  std::vector<char> occupied;
  std::vector<int> band_cells;
  std::vector<long> score;
};

// `start` is T_world_scan (the constrained estimate), `direction` the unconstrained one (unit,
// world frame). The points are scored against every target, the first one (the newest
// keyframe) also deciding which points are informative.
SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params);
SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params, SlideScratch& scratch);

}  // namespace cfear
