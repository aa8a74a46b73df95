#include "cfear/features/hash_grid.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace cfear {

namespace {

// Grows a buffer by half again when it must grow, as push_back does: grids rebuilt scan after
// scan with slightly different sizes then stop allocating once warm.
template <typename Vector>
void reserveGrowing(Vector& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 2);
}

}  // namespace

HashGrid::HashGrid(double cell_size_m) { setCellSize(cell_size_m); }

void HashGrid::setCellSize(double cell_size_m) {
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("HashGrid: cell size must be positive and finite, got " +
                                std::to_string(cell_size_m));
  cell_size_m_ = cell_size_m;
  inv_cell_ = 1.0 / cell_size_m;
}

// Two passes, O(n): count points per cell while hashing, then scatter each point to its
// cell's range (a counting sort by cell).
void HashGrid::build(const std::vector<Point>& points) {
  xs_.clear();
  ys_.clear();
  ids_.clear();
  slots_.clear();
  gridded_.clear();
  unhashable_.clear();
  keys_.clear();
  num_gridded_ = num_cells_ = 0;
  min_cx_ = min_cy_ = std::numeric_limits<std::int64_t>::max();
  max_cx_ = max_cy_ = std::numeric_limits<std::int64_t>::min();
  double extent_m = 0;
  for (const Point& p : points) {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) continue;
    std::int64_t cx, cy;
    if (!cellOf(p.x_m, cx) || !cellOf(p.y_m, cy)) {
      unhashable_.push_back(p);
      continue;
    }
    gridded_.push_back(p);
    keys_.push_back(keyOf(cx, cy));
    min_cx_ = std::min(min_cx_, cx);
    max_cx_ = std::max(max_cx_, cx);
    min_cy_ = std::min(min_cy_, cy);
    max_cy_ = std::max(max_cy_, cy);
    extent_m = std::max(
        {extent_m, std::fabs(static_cast<double>(p.x_m)), std::fabs(static_cast<double>(p.y_m))});
  }
  if (gridded_.empty()) {
    min_cx_ = min_cy_ = 0;
    max_cx_ = max_cy_ = -1;
  }
  // Cell assignment rounds floor(x / cell) within ~1e-16 relative: this covers it.
  slack_m_ = 1e-9 * (extent_m + cell_size_m_);

  // The table holds cells, not points: sized for an expected 4 points per cell at load 1/2,
  // doubled (and the counting pass redone) if the points turn out sparser. A table sized by
  // points would be cleared at a cost of 16 bytes per point on every build.
  std::size_t capacity = 16;
  int bits = 4;
  while (capacity < gridded_.size() / 2) {
    capacity <<= 1;
    ++bits;
  }
  reserveGrowing(slot_of_, gridded_.size());
  slot_of_.resize(gridded_.size());
  for (bool fits = false; !fits;) {
    reserveGrowing(slots_, capacity);
    slots_.assign(capacity, Slot{kEmptyKey, 0, 0});
    slot_mask_ = capacity - 1;
    slot_shift_ = 64 - bits;
    num_cells_ = 0;
    fits = true;
    for (std::size_t i = 0; i < gridded_.size(); ++i) {
      std::size_t s = slotOf(keys_[i]);
      while (slots_[s].key != keys_[i] && slots_[s].key != kEmptyKey) s = (s + 1) & slot_mask_;
      if (slots_[s].key == kEmptyKey) {
        if (2 * (num_cells_ + 1) > capacity) {  // over load 1/2: a table twice as large
          capacity <<= 1;
          ++bits;
          fits = false;
          break;
        }
        slots_[s].key = keys_[i];
        ++num_cells_;
      }
      ++slots_[s].end;  // a count until the prefix sums below
      slot_of_[i] = static_cast<std::uint32_t>(s);
    }
  }
  dense_.clear();
  if (num_cells_ > 0) {
    const double box = (static_cast<double>(max_cx_) - static_cast<double>(min_cx_) + 1) *
                       (static_cast<double>(max_cy_) - static_cast<double>(min_cy_) + 1);
    if (box <= std::max(4096.0, 16.0 * static_cast<double>(num_cells_))) {
      dense_rows_ = static_cast<std::size_t>(max_cy_ - min_cy_ + 1);
      reserveGrowing(dense_, static_cast<std::size_t>(box));
      dense_.assign(static_cast<std::size_t>(box), kNoSlot);
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        if (slots_[i].key == kEmptyKey) continue;
        std::int64_t cx, cy;
        cellOfKey(slots_[i].key, cx, cy);
        dense_[static_cast<std::size_t>(cx - min_cx_) * dense_rows_ +
               static_cast<std::size_t>(cy - min_cy_)] = static_cast<std::uint32_t>(i);
      }
    }
  }
  std::uint32_t offset = 0;
  for (Slot& s : slots_) {
    if (s.key == kEmptyKey) continue;
    const std::uint32_t count = s.end;
    s.begin = s.end = offset;  // `end` is now the write cursor
    offset += count;
  }
  num_gridded_ = gridded_.size();
  const std::size_t total = num_gridded_ + unhashable_.size();
  reserveGrowing(xs_, total);
  reserveGrowing(ys_, total);
  reserveGrowing(ids_, total);
  xs_.resize(total);
  ys_.resize(total);
  ids_.resize(total);
  for (std::size_t i = 0; i < num_gridded_; ++i) {
    const std::uint32_t pos = slots_[slot_of_[i]].end++;
    xs_[pos] = gridded_[i].x_m;
    ys_[pos] = gridded_[i].y_m;
    ids_[pos] = gridded_[i].index;
  }
  for (std::size_t i = 0; i < unhashable_.size(); ++i) {
    xs_[num_gridded_ + i] = unhashable_[i].x_m;
    ys_[num_gridded_ + i] = unhashable_[i].y_m;
    ids_[num_gridded_ + i] = unhashable_[i].index;
  }
}

void HashGrid::cells(std::vector<Cell>& out) const {
  out.clear();
  for (const Slot& s : slots_) {
    if (s.key == kEmptyKey) continue;
    Cell c{0, 0, s.begin, s.end};
    cellOfKey(s.key, c.cx, c.cy);
    out.push_back(c);
  }
}

void HashGrid::offer(std::size_t j, float qx, float qy, std::size_t k,
                     std::vector<Neighbour>& heap) const {
  const float dx = xs_[j] - qx, dy = ys_[j] - qy;
  const Neighbour n{dx * dx + dy * dy, ids_[j]};
  if (heap.size() < k) {
    heap.push_back(n);
    std::push_heap(heap.begin(), heap.end());
  } else if (n < heap.front()) {
    std::pop_heap(heap.begin(), heap.end());
    heap.back() = n;
    std::push_heap(heap.begin(), heap.end());
  }
}

bool HashGrid::ringSearch(float qx, float qy, std::int64_t qcx, std::int64_t qcy, std::size_t k,
                          std::vector<Neighbour>& heap) const {
  for (std::size_t j = num_gridded_; j < ids_.size(); ++j) offer(j, qx, qy, k, heap);
  // Whether a region whose squared distance is at least `bound_sqr` (shrunk for rounding, see
  // cellBoundSqr) can still hold one of the k nearest.
  const auto may_improve = [&](double bound_sqr) {
    return heap.size() < k || bound_sqr <= static_cast<double>(heap.front().sqr_distance);
  };
  const double c = cell_size_m_;
  // Probing an empty cell costs about as much as scanning a few points: past this many
  // probes a linear scan is cheaper (a far query over a sparse grid), and the caller does one.
  const std::size_t budget = num_gridded_ / 4 + 64;
  std::size_t probed = 0, seen = 0;
  const auto visit_cell = [&](std::int64_t cx, std::int64_t cy) {
    ++probed;
    if (!may_improve(cellBoundSqr(qx, qy, cx, cy))) return;
    if (const Slot* s = findCell(cx, cy)) {
      for (std::size_t j = s->begin; j < s->end; ++j) offer(j, qx, qy, k, heap);
      seen += s->end - s->begin;
    }
  };
  const auto row = [&](std::int64_t cx0, std::int64_t cx1, std::int64_t cy) {
    for (std::int64_t cx = cx0; cx <= cx1 && probed <= budget; ++cx) visit_cell(cx, cy);
  };
  const auto column = [&](std::int64_t cx, std::int64_t cy0, std::int64_t cy1) {
    for (std::int64_t cy = cy0; cy <= cy1 && probed <= budget; ++cy) visit_cell(cx, cy);
  };
  // Rings closer than r0 lie wholly outside the occupied box; past r_max none is left.
  const std::int64_t r0 =
      std::max({std::int64_t{0}, min_cx_ - qcx, qcx - max_cx_, min_cy_ - qcy, qcy - max_cy_});
  const std::int64_t r_max = std::max({qcx - min_cx_, max_cx_ - qcx, qcy - min_cy_, max_cy_ - qcy});
  for (std::int64_t r = r0; r <= r_max; ++r) {
    // Ring r: the cells at Chebyshev distance r from the query's cell, clipped to the box.
    const std::int64_t x0 = std::max(qcx - r, min_cx_), x1 = std::min(qcx + r, max_cx_);
    const std::int64_t y0 = std::max(qcy - r + 1, min_cy_), y1 = std::min(qcy + r - 1, max_cy_);
    if (qcy - r >= min_cy_) row(x0, x1, qcy - r);
    if (r > 0 && qcy + r <= max_cy_) row(x0, x1, qcy + r);
    if (qcx - r >= min_cx_) column(qcx - r, y0, y1);
    if (r > 0 && qcx + r <= max_cx_) column(qcx + r, y0, y1);
    if (seen == num_gridded_) return true;
    if (probed > budget) return false;  // the ring may be incomplete: the bound below would lie
    // Every point not yet seen lies outside the square of rings 0..r.
    const double outside = std::min(
        {qx - static_cast<double>(qcx - r) * c, static_cast<double>(qcx + r + 1) * c - qx,
         qy - static_cast<double>(qcy - r) * c, static_cast<double>(qcy + r + 1) * c - qy});
    const double g = std::max(0.0, outside - slack_m_);
    if (!may_improve(g * g * (1 - kRelativeSlack))) return true;
  }
  return true;
}

void HashGrid::nearestK(float qx, float qy, int k, std::vector<Neighbour>& out) const {
  out.clear();
  if (k <= 0 || ids_.empty() || !std::isfinite(qx) || !std::isfinite(qy)) return;
  const std::size_t kk = std::min(static_cast<std::size_t>(k), ids_.size());
  out.reserve(kk);
  std::int64_t qcx = 0, qcy = 0;
  const bool use_grid = kk < ids_.size() && num_gridded_ > 0 && cellOf(qx, qcx) && cellOf(qy, qcy);
  if (!use_grid || !ringSearch(qx, qy, qcx, qcy, kk, out)) {
    out.clear();
    for (std::size_t j = 0; j < ids_.size(); ++j) offer(j, qx, qy, kk, out);
  }
  std::sort_heap(out.begin(), out.end());
}

void HashGrid::withinRadius(float qx, float qy, double radius, unsigned max_nn, bool sorted,
                            std::vector<Neighbour>& out) const {
  out.clear();
  if (ids_.empty() || !(radius > 0) || !std::isfinite(qx) || !std::isfinite(qy)) return;
  const double r2 = radius * radius;
  visitDisc(qx, qy, radius, [&](std::size_t j) {
    const float dx = xs_[j] - qx, dy = ys_[j] - qy;
    const float d2 = dx * dx + dy * dy;
    if (d2 <= r2) out.push_back({d2, ids_[j]});
  });
  if (max_nn > 0 && out.size() > max_nn) {
    std::nth_element(out.begin(), out.begin() + (max_nn - 1), out.end());
    out.resize(max_nn);
  }
  if (sorted) std::sort(out.begin(), out.end());
}

}  // namespace cfear
