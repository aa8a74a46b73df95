#include "cfear/registration/slide_along.h"

#include <algorithm>
#include <cmath>

namespace cfear {

void PointOccupancy::build(const RadarPoints& points, const SlideParams& params) {
  // The keyframe's points reach further than the scan's (by the margin): a scan point within
  // its reach is then never unmatched only because the keyframe, a few metres back, did not
  // keep the point it would land on (that would pull the shift towards the keyframe).
  const double keep_m = params.reach_m + params.keyframe_margin_m;
  reach_m_ = keep_m + params.inlier_m;
  inv_cell_ = 1.0 / params.cell_m;
  size_ = static_cast<std::size_t>(std::ceil(2 * reach_m_ * inv_cell_));
  bits_.assign((size_ * size_ + 63) / 64, 0);
  // Each point's disc of cells whose centre lies within inlier_m, as one run of cells per row
  // of the disc: a run is at most 2 r + 1 < 64 cells, so it sets bits in one or two words.
  const long r_cells = static_cast<long>(std::ceil(params.inlier_m * inv_cell_));
  const double r2_cells = params.inlier_m * inv_cell_ * params.inlier_m * inv_cell_;
  const long last = static_cast<long>(size_) - 1;
  long previous_ix = -1, previous_iy = -1;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / params.max_keyframe_points);
  for (std::size_t n = 0; n < points.size(); n += stride) {
    const RadarPoint& p = points[n];
    if (!(p.x_m * p.x_m + p.y_m * p.y_m <= keep_m * keep_m)) continue;  // also NaN
    const double cx = (p.x_m + reach_m_) * inv_cell_, cy = (p.y_m + reach_m_) * inv_cell_;
    const auto ix = static_cast<long>(cx), iy = static_cast<long>(cy);
    // Neighbouring bins of one azimuth often share a cell: their discs differ by less than a
    // cell, which the inlier radius does not resolve anyway.
    if (ix == previous_ix && iy == previous_iy) continue;
    previous_ix = ix;
    previous_iy = iy;
    for (long dy = -r_cells; dy <= r_cells; ++dy) {
      const long y = iy + dy;
      if (y < 0 || y > last) continue;
      const double ey = y + 0.5 - cy;
      const double half = r2_cells - ey * ey;
      if (half < 0) continue;
      // Cells x with (x + 0.5 - cx)^2 <= half: from ceil(lo) to floor(hi), clipped to the
      // bitmap. Both are taken by truncation, which equals floor for the non-negative values
      // left after the clipping (std::ceil and std::floor are library calls here).
      const double reach = std::sqrt(half);
      const double lo = cx - 0.5 - reach, hi = cx - 0.5 + reach;
      if (hi < 0) continue;
      const auto hi_cell = static_cast<long>(hi);
      long lo_cell = 0;
      if (lo > 0) {
        lo_cell = static_cast<long>(lo);
        lo_cell += static_cast<double>(lo_cell) < lo;
      }
      const long x0 = lo_cell, x1 = std::min(last, hi_cell);
      if (x0 > x1) continue;
      const std::size_t i0 = static_cast<std::size_t>(y) * size_ + static_cast<std::size_t>(x0);
      const std::size_t i1 = static_cast<std::size_t>(y) * size_ + static_cast<std::size_t>(x1);
      const std::size_t w0 = i0 >> 6, w1 = i1 >> 6;
      const std::uint64_t from = ~std::uint64_t{0} << (i0 & 63);
      const std::uint64_t to = ~std::uint64_t{0} >> (63 - (i1 & 63));
      if (w0 == w1) {
        bits_[w0] |= from & to;
      } else {
        bits_[w0] |= from;
        bits_[w1] |= to;
      }
    }
  }
}

SlideResult slideAlong(const RadarPoints& scan_points, const std::vector<SlideTarget>& targets,
                       const Se2& start, const Eigen::Vector2d& direction,
                       const SlideParams& params) {
  SlideResult result;
  if (targets.empty() || scan_points.empty() || !(params.step_m > 0)) return result;
  for (const SlideTarget& target : targets)
    if (!target.points || target.points->empty()) return result;
  // The scan's points in each target's frame at the start, and the direction there.
  struct Frame {
    Eigen::Matrix2d R;
    Eigen::Vector2d t, u;
  };
  std::vector<Frame> frames;
  for (const SlideTarget& target : targets) {
    const Se2 relative = between(target.pose, start);
    frames.push_back({relative.rotation(), relative.translation(),
                      target.pose.rotation().transpose() * direction.normalized()});
  }
  const std::size_t stride = std::max<std::size_t>(1, scan_points.size() / params.max_points);
  const int steps = static_cast<int>(std::floor(params.window_m / params.step_m));
  std::vector<Eigen::Vector2d> informative;  // in the scan's frame
  const PointOccupancy& newest = *targets.front().points;
  const Frame& f0 = frames.front();
  for (std::size_t i = 0; i < scan_points.size(); i += stride) {
    const RadarPoint& p = scan_points[i];
    if (!(p.x_m * p.x_m + p.y_m * p.y_m <= params.reach_m * params.reach_m)) continue;
    const Eigen::Vector2d ps(p.x_m, p.y_m);
    const Eigen::Vector2d q = f0.R * ps + f0.t;
    const Eigen::Vector2d a = q - params.window_m * f0.u, b = q + params.window_m * f0.u;
    if (newest.occupied(a.x(), a.y()) && newest.occupied(q.x(), q.y()) &&
        newest.occupied(b.x(), b.y()))
      continue;  // on structure along the direction: lands anywhere
    informative.push_back(ps);
  }
  result.informative = static_cast<int>(informative.size());
  if (informative.empty()) return result;
  // Static points land at the same shift on every target; a moving car's points land on
  // each at another shift, so summing over targets taken at different times favours the
  // static world. (The odometry passes only the newest keyframe: on the simulated highway
  // adding the oldest blurred the peaks more than it removed traffic.)
  std::vector<int> landed(2 * steps + 1, 0);
  std::vector<Eigen::Vector2d> moved(informative.size());
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Frame& f = frames[k];
    for (std::size_t i = 0; i < informative.size(); ++i) moved[i] = f.R * informative[i] + f.t;
    for (int s = -steps; s <= steps; ++s) {
      const Eigen::Vector2d shift = s * params.step_m * f.u;
      int n = 0;
      for (const Eigen::Vector2d& q : moved)
        n += targets[k].points->occupied(q.x() + shift.x(), q.y() + shift.y());
      landed[s + steps] += n;
    }
  }
  // max_element: the first of equal best shifts (minmax_element would give the last).
  const auto best = std::max_element(landed.begin(), landed.end());
  const auto worst = std::min_element(landed.begin(), landed.end());
  result.gain = *best - *worst;
  const int first = static_cast<int>(best - landed.begin());
  int last = first;  // the run of best shifts (a plateau as wide as the inlier disc allows)
  while (last + 1 < static_cast<int>(landed.size()) && landed[last + 1] == *best) ++last;
  // The best shift away from this peak (farther than two inlier radii): moving traffic,
  // vegetation and structure that is only roughly along the direction give broad or
  // several peaks, and then the points do not fix the shift.
  const int apart = static_cast<int>(std::ceil(2 * params.inlier_m / params.step_m));
  int rival = 0;
  for (int i = 0; i < static_cast<int>(landed.size()); ++i)
    if (i < first - apart || i > last + apart) rival = std::max(rival, landed[i]);
  result.prominence = *best > 0 ? static_cast<double>(*best - rival) / *best : 0.0;
  if (result.gain < params.min_gain || result.prominence < params.min_prominence ||
      result.gain < params.min_gain_share * result.informative)
    return result;
  result.shift_m = (0.5 * (first + last) - steps) * params.step_m;
  result.found = true;
  return result;
}

}  // namespace cfear
