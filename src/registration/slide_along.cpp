#include "cfear/registration/slide_along.h"

#include <algorithm>
#include <cmath>

namespace cfear {

namespace {

constexpr int kRings = 3;  // PointField's levels

// Adds to score[i] the field values of the points moved by shift (i - steps) * step_m along
// u, for i = first, first + stride, ... up to last: one lookup per point and shift. The
// points are in the scan's frame, (R, t) takes them to the field's.
void scoreShifts(const std::vector<Eigen::Vector2d>& points, const Eigen::Matrix2d& R,
                 const Eigen::Vector2d& t, const Eigen::Vector2d& u, const PointField& field,
                 double step_m, int steps, int first, int last, int stride,
                 std::vector<long>& score) {
  const double inv = field.cellsPerMetre(), side = static_cast<double>(field.side());
  const std::uint8_t* cells = field.cells();
  const Eigen::Vector2d step = step_m * inv * u;  // in cells, from one shift to the next
  for (const Eigen::Vector2d& p : points) {
    // The point's cell coordinates at shift index 0.
    const Eigen::Vector2d c0 =
        (R * p + t + Eigen::Vector2d::Constant(field.reach_m())) * inv - steps * step;
    const Eigen::Vector2d a = c0 + first * step, b = c0 + last * step;
    const bool inside = a.minCoeff() >= 0 && b.minCoeff() >= 0 && a.maxCoeff() < side &&
                        b.maxCoeff() < side;  // every shift inside: no test per shift
    for (int i = first; i <= last; i += stride) {
      const Eigen::Vector2d c = c0 + i * step;
      if (inside || (c.x() >= 0 && c.y() >= 0 && c.x() < side && c.y() < side))  // also NaN
        score[i] +=
            cells[static_cast<std::size_t>(c.y()) * field.side() + static_cast<std::size_t>(c.x())];
    }
  }
}

}  // namespace

void PointField::build(const RadarPoints& points, const SlideParams& params) {
  // The keyframe's points reach further than the scan's (by the margin): a scan point within
  // its reach is then never unmatched only because the keyframe, a few metres back, did not
  // keep the point it would land on (that would pull the shift towards the keyframe).
  const double keep_m = params.reach_m + params.keyframe_margin_m;
  const double outer_m = kRings * params.ring_m;
  reach_m_ = keep_m + outer_m;
  inv_cell_ = 1.0 / params.cell_m;
  size_ = static_cast<std::size_t>(std::ceil(2 * reach_m_ * inv_cell_));
  cells_.assign(size_ * size_, 0);
  // The disc of cells around a point's cell, each with its level (cell centres measured from
  // the point's cell centre: within a cell of the exact distance, which the rings, 1.5 cells
  // wide, do not resolve anyway). Made once for the parameters.
  if (disc_.empty() || disc_ring_m_ != params.ring_m || disc_cell_m_ != params.cell_m) {
    disc_.clear();
    const long r_cells = static_cast<long>(std::ceil(outer_m * inv_cell_));
    for (long dy = -r_cells; dy <= r_cells; ++dy)
      for (long dx = -r_cells; dx <= r_cells; ++dx) {
        const double d_m = std::hypot(static_cast<double>(dx), static_cast<double>(dy)) / inv_cell_;
        const int level = kRings - static_cast<int>(std::ceil(d_m / params.ring_m - 1e-9)) + 1;
        if (level >= 1)
          disc_.push_back({dx, dy, 0, static_cast<std::uint8_t>(std::min(level, kRings))});
      }
    disc_ring_m_ = params.ring_m;
    disc_cell_m_ = params.cell_m;
  }
  const long last = static_cast<long>(size_) - 1;
  long r_disc = 0;
  for (Offset& o : disc_) {
    o.linear = o.dy * static_cast<long>(size_) + o.dx;
    r_disc = std::max({r_disc, std::abs(o.dx), std::abs(o.dy)});
  }
  long previous_ix = -1, previous_iy = -1;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / params.max_keyframe_points);
  for (std::size_t n = 0; n < points.size(); n += stride) {
    const RadarPoint& p = points[n];
    if (!(p.x_m * p.x_m + p.y_m * p.y_m <= keep_m * keep_m)) continue;  // also NaN
    const auto ix = static_cast<long>((p.x_m + reach_m_) * inv_cell_);
    const auto iy = static_cast<long>((p.y_m + reach_m_) * inv_cell_);
    // Neighbouring bins of one azimuth often share a cell: their discs are the same.
    if (ix == previous_ix && iy == previous_iy) continue;
    previous_ix = ix;
    previous_iy = iy;
    if (ix >= r_disc && iy >= r_disc && ix <= last - r_disc && iy <= last - r_disc) {
      // The whole disc inside the field (nearly every point): no test per cell.
      std::uint8_t* centre = cells_.data() + iy * static_cast<long>(size_) + ix;
      for (const Offset& o : disc_) centre[o.linear] = std::max(centre[o.linear], o.level);
      continue;
    }
    for (const Offset& o : disc_) {
      const long x = ix + o.dx, y = iy + o.dy;
      if (x < 0 || y < 0 || x > last || y > last) continue;
      std::uint8_t& cell =
          cells_[static_cast<std::size_t>(y) * size_ + static_cast<std::size_t>(x)];
      cell = std::max(cell, o.level);
    }
  }
}

SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params) {
  SlideScratch scratch;
  return slideAlong(scan_points, targets, start, direction, params, scratch);
}

SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params, SlideScratch& scratch) {
  SlideResult result;
  if (targets.empty() || scan_points.empty() || !(params.step_m > 0)) return result;
  for (const SlideTarget& target : targets)
    if (!target.points || target.points->empty()) return result;
  // The scan's points in each target's frame at the start, and the direction there.
  using Frame = SlideScratch::Frame;
  std::vector<Frame>& frames = scratch.frames;
  frames.clear();
  for (const SlideTarget& target : targets) {
    const Se2 relative = between(target.pose, start);
    frames.push_back({relative.rotation(), relative.translation(),
                      target.pose.rotation().transpose() * direction.normalized()});
  }
  const std::size_t stride = std::max<std::size_t>(1, scan_points.size() / params.max_points);
  const int steps = static_cast<int>(std::floor(params.window_m / params.step_m));
  std::vector<Eigen::Vector2d>& informative = scratch.informative;  // in the scan's frame
  informative.clear();
  const PointField& newest = *targets.front().points;
  const Frame& f0 = frames.front();
  const double lo2 = params.min_range_m * params.min_range_m, hi2 = params.reach_m * params.reach_m;
  // The lines along the direction, in the scan's frame: band b (across) x cell a (along).
  const Eigen::Vector2d along = start.rotation().transpose() * direction.normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  const int bands = static_cast<int>(std::ceil(2 * params.reach_m / params.line_band_m));
  const int cells = static_cast<int>(std::ceil(2 * params.reach_m / params.line_cell_m));
  const auto bandOf = [&](const Eigen::Vector2d& p) {
    const double b = (p.dot(across) + params.reach_m) / params.line_band_m;
    return b >= 0 && b < bands ? static_cast<int>(b) : -1;
  };
  std::vector<char>& occupied = scratch.occupied;
  occupied.assign(static_cast<std::size_t>(bands) * cells, 0);
  std::vector<int>& band_cells = scratch.band_cells;
  band_cells.assign(bands, 0);
  for (std::size_t i = 0; i < scan_points.size(); i += stride) {
    const RadarPoint& p = scan_points[i];
    const double r2 = p.x_m * p.x_m + p.y_m * p.y_m;
    if (!(r2 >= lo2 && r2 <= hi2)) continue;  // also NaN
    const Eigen::Vector2d ps(p.x_m, p.y_m);
    const int b = bandOf(ps);
    const double a = (ps.dot(along) + params.reach_m) / params.line_cell_m;
    if (b < 0 || !(a >= 0 && a < cells)) continue;
    char& o = occupied[static_cast<std::size_t>(b) * cells + static_cast<std::size_t>(a)];
    band_cells[b] += !o;
    o = 1;
  }
  const auto onLine = [&](int b) {
    for (int d = -1; d <= 1; ++d)
      if (b + d >= 0 && b + d < bands && band_cells[b + d] >= params.min_line_cells) return true;
    return false;
  };
  for (std::size_t i = 0; i < scan_points.size(); i += stride) {
    const RadarPoint& p = scan_points[i];
    const double r2 = p.x_m * p.x_m + p.y_m * p.y_m;
    if (!(r2 >= lo2 && r2 <= hi2)) continue;  // also NaN
    const Eigen::Vector2d ps(p.x_m, p.y_m);
    const int band = bandOf(ps);
    if (band >= 0 && onLine(band)) continue;
    const Eigen::Vector2d q = f0.R * ps + f0.t;
    const Eigen::Vector2d a = q - params.window_m * f0.u, b = q + params.window_m * f0.u;
    // Within two rings of a keyframe point at both ends and in the middle: on structure
    // along the direction, it lands anywhere.
    if (newest.value(a.x(), a.y()) >= kRings - 1 && newest.value(q.x(), q.y()) >= kRings - 1 &&
        newest.value(b.x(), b.y()) >= kRings - 1)
      continue;
    informative.push_back(ps);
  }
  result.informative = static_cast<int>(informative.size());
  if (informative.empty()) return result;
  // Coarse to fine: every ring's width of shifts first (the field is smooth at that scale),
  // then every step around the best of them. The rival and the worst are read off the coarse
  // shifts.
  std::vector<long>& score = scratch.score;
  const int last_shift = 2 * steps;
  const int coarse = std::max(1, static_cast<int>(std::lround(params.ring_m / params.step_m)));
  score.assign(last_shift + 1, 0);
  const auto scoreAll = [&](int first, int last, int every) {
    for (std::size_t k = 0; k < targets.size(); ++k)
      scoreShifts(informative, frames[k].R, frames[k].t, frames[k].u, *targets[k].points,
                  params.step_m, steps, first, last, every, score);
  };
  scoreAll(0, last_shift, coarse);
  int coarse_best = 0;  // the first of equal best coarse shifts
  long worst = score[0];
  for (int i = 0; i <= last_shift; i += coarse) {
    if (score[i] > score[coarse_best]) coarse_best = i;
    worst = std::min(worst, score[i]);
  }
  // The fine shifts between the coarse ones beside the best.
  const int fine_from = std::max(0, coarse_best - coarse + 1);
  const int fine_to = std::min(last_shift, coarse_best + coarse - 1);
  for (int i = fine_from; i <= fine_to; ++i)
    if (i % coarse != 0) score[i] = 0;
  for (int i = fine_from; i <= fine_to; ++i)
    if (i % coarse != 0) scoreAll(i, i, 1);
  int first = fine_from;  // the first of equal best shifts, and the run of them
  for (int i = fine_from; i <= fine_to; ++i)
    if (score[i] > score[first]) first = i;
  const long best = score[first];
  int last = first;
  while (last + 1 <= fine_to && score[last + 1] == best) ++last;
  const double most = static_cast<double>(kRings) * informative.size() * targets.size();
  result.gain = static_cast<double>(best - worst) / most;
  // The best coarse shift away from this peak (farther than four rings, beyond the peak's own
  // shoulders): moving traffic, vegetation and structure that is only roughly along the
  // direction give broad or several peaks, and then the points do not fix the shift.
  const int apart = static_cast<int>(std::ceil(4 * params.ring_m / params.step_m));
  long rival = 0;
  for (int i = 0; i <= last_shift; i += coarse)
    if (i < first - apart || i > last + apart) rival = std::max(rival, score[i]);
  result.prominence = best > 0 ? static_cast<double>(best - rival) / best : 0.0;
  if (result.prominence < params.min_prominence || result.gain < params.min_gain_share)
    return result;
  result.shift_m = (0.5 * (first + last) - steps) * params.step_m;
  result.found = true;
  return result;
}

}  // namespace cfear
