#pragma once
// HashGrid: exact neighbour search in the plane on a hashed grid of square cells.
//
// CFEAR's registration asks, for each of ~200 current features and each keyframe, for the
// single nearest keyframe feature within the association radius (2-4 m, docs/method.md,
// step 4); the 2024 paper replaced the k-d tree there with a hash table, which made 10
// keyframes affordable. With cells about as large as that radius a query reads 2x2 to 3x3
// cells, and building is two passes over the points. The grid surface points (step 3) gather
// each centroid's points with the same structure.
//
// Points are stored grouped by cell in flat x / y / index arrays (cell -> [begin, end)), so a
// query streams contiguous floats. Non-finite points are not stored. Points too far out to
// hash (|coordinate| / cell_size >= 2^30) are kept in a short list that every query scans, so
// no finite point is ever lost. Ties between equal distances go to the lower index.
// cfear::HashGridSearch (cfear/pcl/hash_grid_search.h) offers it to PCL as a
// pcl::search::Search.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cfear {

class HashGrid {
 public:
  struct Point {
    float x_m, y_m;
    int index;  // the caller's name for the point, returned by every query
  };
  // Ordered by (squared distance, index): the tie rule of every query.
  struct Neighbour {
    float sqr_distance;
    int index;
    bool operator<(const Neighbour& o) const {
      return sqr_distance < o.sqr_distance || (sqr_distance == o.sqr_distance && index < o.index);
    }
    bool operator==(const Neighbour& o) const {
      return sqr_distance == o.sqr_distance && index == o.index;
    }
  };

  // Throws std::invalid_argument unless the cell size is positive and finite.
  explicit HashGrid(double cell_size_m = 3.0);
  // Takes effect at the next build().
  void setCellSize(double cell_size_m);
  double cellSize() const { return cell_size_m_; }

  // Replaces the stored points, O(n); buffers are reused from build to build.
  void build(const std::vector<Point>& points);
  void clear() { build({}); }

  // The nearest point with squared distance <= radius^2 (radius <= 0 or NaN finds nothing).
  // Reads only the cells the disc overlaps: the registration's hot path.
  bool nearestWithin(float x, float y, float radius, int& index, float& sqr_distance) const;

  // Calls f(index, sqr_distance) for every point with squared distance <= radius^2, in
  // storage order (the cells the disc overlaps, row by row; within a cell, build order).
  template <typename F>
  void forEachWithin(float x, float y, float radius, F&& f) const {
    const float r2 = radius * radius;
    visitDisc(x, y, radius, [&](std::size_t j) {
      const float dx = xs_[j] - x, dy = ys_[j] - y;
      const float d2 = dx * dx + dy * dy;
      if (d2 <= r2) f(ids_[j], d2);
    });
  }

  // The k nearest, sorted by (squared distance, index); fewer if fewer points are stored.
  // A non-finite query or k <= 0 finds nothing.
  void nearestK(float x, float y, int k, std::vector<Neighbour>& out) const;
  // Every point with squared distance <= radius^2; with max_nn > 0 only the max_nn nearest.
  // Sorted by (squared distance, index) when `sorted`, else in storage order.
  void withinRadius(float x, float y, double radius, unsigned max_nn, bool sorted,
                    std::vector<Neighbour>& out) const;

  std::size_t size() const { return ids_.size(); }  // stored points
  std::size_t numCells() const { return num_cells_; }

  // The occupied cells, each with its stored entries [begin, end) (entryX/entryY/entryIndex),
  // in table order; a cell's entries are in build order. Points too far out to hash are in no
  // cell. For callers that work cell by cell (the grid surface points' centroids).
  struct Cell {
    std::int64_t cx, cy;  // floor(x / cell size), floor(y / cell size)
    std::uint32_t begin, end;
  };
  void cells(std::vector<Cell>& out) const;
  float entryX(std::size_t j) const { return xs_[j]; }
  float entryY(std::size_t j) const { return ys_[j]; }
  int entryIndex(std::size_t j) const { return ids_[j]; }

 private:
  struct Slot {
    std::uint64_t key;
    std::uint32_t begin, end;  // entries of the cell in xs_ / ys_ / ids_
  };
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
  // Keeps cell coordinates in 31 bits, so two pack into a key that is never kEmptyKey.
  static constexpr double kMaxCell = 1073741824.0;  // 2^30
  // Queries grow their cell windows by this much so that float rounding of distances and of
  // cell assignment can never hide a point that is within the radius.
  static constexpr double kRelativeSlack = 1e-5;

  // Offers entry j to a max-heap of at most k neighbours.
  void offer(std::size_t j, float qx, float qy, std::size_t k, std::vector<Neighbour>& heap) const;
  // k nearest by rings of cells around the query's cell (qcx, qcy); false if it gave up
  // because probing empty cells would cost more than a linear scan.
  bool ringSearch(float qx, float qy, std::int64_t qcx, std::int64_t qcy, std::size_t k,
                  std::vector<Neighbour>& heap) const;

  bool cellOf(double v, std::int64_t& c) const {
    const double s = std::floor(v * inv_cell_);
    if (!(std::fabs(s) < kMaxCell)) return false;  // also rejects NaN
    c = static_cast<std::int64_t>(s);
    return true;
  }
  static std::uint64_t keyOf(std::int64_t cx, std::int64_t cy) {
    const auto offset = static_cast<std::int64_t>(kMaxCell);
    return (static_cast<std::uint64_t>(cx + offset) << 32) |
           static_cast<std::uint64_t>(cy + offset);
  }
  static void cellOfKey(std::uint64_t key, std::int64_t& cx, std::int64_t& cy) {
    const auto offset = static_cast<std::int64_t>(kMaxCell);
    cx = static_cast<std::int64_t>(key >> 32) - offset;
    cy = static_cast<std::int64_t>(key & 0xffffffffu) - offset;
  }
  // Fibonacci hashing: the top bits of key * 2^64 / phi spread neighbouring cells apart.
  std::size_t slotOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> slot_shift_);
  }
  const Slot* findCell(std::int64_t cx, std::int64_t cy) const {
    if (!dense_.empty()) {
      if (cx < min_cx_ || cx > max_cx_ || cy < min_cy_ || cy > max_cy_) return nullptr;
      const std::uint32_t slot = dense_[static_cast<std::size_t>(cx - min_cx_) * dense_rows_ +
                                        static_cast<std::size_t>(cy - min_cy_)];
      return slot == kNoSlot ? nullptr : &slots_[slot];
    }
    const std::uint64_t key = keyOf(cx, cy);
    for (std::size_t i = slotOf(key);; i = (i + 1) & slot_mask_) {
      if (slots_[i].key == key) return &slots_[i];
      if (slots_[i].key == kEmptyKey) return nullptr;
    }
  }
  // The cells [a, b] (floored cell coordinates) clipped to the occupied [cmin, cmax] as
  // [lo, hi]; false if they miss it. Compares in double: a and b may be far out of range.
  static bool clipRange(double a, double b, std::int64_t cmin, std::int64_t cmax, std::int64_t& lo,
                        std::int64_t& hi) {
    if (!(b >= static_cast<double>(cmin) && a <= static_cast<double>(cmax))) return false;
    lo = a < static_cast<double>(cmin) ? cmin : static_cast<std::int64_t>(a);
    hi = b > static_cast<double>(cmax) ? cmax : static_cast<std::int64_t>(b);
    return true;
  }

  // Which stored entries a disc can reach: none but the unhashable list, the cells
  // [x0, x1] x [y0, y1] (clipped to the occupied box) plus that list, or, for a huge disc
  // over a sparse grid where streaming every entry is cheaper than probing cells, all.
  enum class Cells { kNone, kBox, kAll };
  Cells discCells(double x, double y, double radius, std::int64_t& x0, std::int64_t& x1,
                  std::int64_t& y0, std::int64_t& y1) const {
    if (!(radius > 0) || num_gridded_ == 0) return Cells::kNone;  // also rejects NaN
    const double r = radius * (1 + kRelativeSlack) + slack_m_;
    if (!clipRange(std::floor((x - r) * inv_cell_), std::floor((x + r) * inv_cell_), min_cx_,
                   max_cx_, x0, x1) ||
        !clipRange(std::floor((y - r) * inv_cell_), std::floor((y + r) * inv_cell_), min_cy_,
                   max_cy_, y0, y1))
      return Cells::kNone;
    const double box = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1);
    return box > static_cast<double>(num_cells_) ? Cells::kAll : Cells::kBox;
  }

  // A lower bound of the squared distance from (x, y) to any point in cell (cx, cy), shrunk
  // by the slack so that float rounding never makes a skipped point the nearer one.
  double cellBoundSqr(double x, double y, std::int64_t cx, std::int64_t cy) const {
    const double c = cell_size_m_;
    const double gx =
        std::max({0.0, static_cast<double>(cx) * c - x, x - static_cast<double>(cx + 1) * c});
    const double gy =
        std::max({0.0, static_cast<double>(cy) * c - y, y - static_cast<double>(cy + 1) * c});
    const double g = std::max(0.0, std::sqrt(gx * gx + gy * gy) - slack_m_);
    return g * g * (1 - kRelativeSlack);
  }

  // Calls visit(j) for every stored entry j that may lie within `radius` of (x, y).
  template <typename Visit>
  void visitDisc(double x, double y, double radius, Visit&& visit) const {
    if (!(radius > 0)) return;
    std::int64_t x0, x1, y0, y1;
    const Cells cells = discCells(x, y, radius, x0, x1, y0, y1);
    for (std::size_t j = cells == Cells::kAll ? 0 : num_gridded_; j < ids_.size(); ++j) visit(j);
    if (cells != Cells::kBox) return;
    for (std::int64_t cx = x0; cx <= x1; ++cx)
      for (std::int64_t cy = y0; cy <= y1; ++cy)
        if (const Slot* s = findCell(cx, cy))
          for (std::size_t j = s->begin; j < s->end; ++j) visit(j);
  }

  // The registration's case: a disc no wider than half a cell (the odometry's keyframe grids
  // have cells twice the largest association radius) lies within the 2 x 2 cells around the
  // query's quarter of its cell, so four probes answer it, with no window to clip and no
  // bounds to compute. Calls consider(j) for the entries of those cells and returns true; false
  // (nothing called) if the disc is wider, the query is not hashable or unhashable points
  // exist: the general path then answers. best_d2() is the squared distance a point must
  // beat (the radius squared until one is found).
  template <typename Consider, typename Best>
  bool nearestWithinQuadrant(float x, float y, float radius, Consider&& consider,
                             Best&& best_d2) const {
    if (num_gridded_ == 0 || num_gridded_ != ids_.size()) return false;
    const double reach = (radius * (1 + kRelativeSlack) + slack_m_) * inv_cell_;
    if (!(reach < 0.49)) return false;  // the margin absorbs the rounding of x * inv_cell_
    const double sx = x * inv_cell_, sy = y * inv_cell_;
    const double fx = std::floor(sx), fy = std::floor(sy);
    if (!(std::fabs(fx) < kMaxCell - 2) || !(std::fabs(fy) < kMaxCell - 2)) return false;
    const auto cx = static_cast<std::int64_t>(fx), cy = static_cast<std::int64_t>(fy);
    const bool low_x = sx - fx < 0.5, low_y = sy - fy < 0.5;
    const std::int64_t ox = low_x ? cx - 1 : cx + 1, oy = low_y ? cy - 1 : cy + 1;
    const auto scan = [&](std::int64_t i, std::int64_t j) {
      if (i < min_cx_ || i > max_cx_ || j < min_cy_ || j > max_cy_) return;
      if (const Slot* s = findCell(i, j))
        for (std::size_t e = s->begin; e < s->end; ++e) consider(e);
    };
    // The own cell first; a neighbour only if the query is nearer to it than the best so far
    // (or the radius): with cells sized for the widest radius, the small radii of the later
    // outer iterations rarely reach past the own cell. The gaps are shrunk by the slack, so
    // rounding never skips a cell that holds the answer.
    scan(cx, cy);
    const double c = cell_size_m_;
    const double gx = std::max(0.0, (low_x ? sx - fx : fx + 1 - sx) * c - slack_m_);
    const double gy = std::max(0.0, (low_y ? sy - fy : fy + 1 - sy) * c - slack_m_);
    const auto reachable = [&](double gap_sqr) {
      return gap_sqr * (1 - kRelativeSlack) <= static_cast<double>(best_d2());
    };
    const bool near_x = reachable(gx * gx), near_y = reachable(gy * gy);
    if (near_x) scan(ox, cy);
    if (near_y) scan(cx, oy);
    if (near_x && near_y && reachable(gx * gx + gy * gy)) scan(ox, oy);
    return true;
  }

  double cell_size_m_;
  double inv_cell_;
  double slack_m_ = 0;       // absolute slack for cell windows, scaled to the points' extent
  std::vector<Slot> slots_;  // open addressing, power-of-two size, load <= 1/2
  // When the occupied box has few cells (a keyframe: ~40 x 40 cells of 8 m), every cell of
  // the box maps straight to its slot (kNoSlot: empty), so a probe is one load, not a hash.
  static constexpr std::uint32_t kNoSlot = ~std::uint32_t{0};
  std::vector<std::uint32_t> dense_;  // [(cx - min_cx_) * dense_rows_ + (cy - min_cy_)]
  std::size_t dense_rows_ = 0;
  std::size_t slot_mask_ = 0;
  int slot_shift_ = 63;
  std::vector<float> xs_, ys_;
  std::vector<int> ids_;         // the caller's index of each entry
  std::size_t num_gridded_ = 0;  // entries [0, num_gridded_) are in cells, the rest unhashable
  std::size_t num_cells_ = 0;
  std::int64_t min_cx_ = 0, max_cx_ = -1, min_cy_ = 0, max_cy_ = -1;  // occupied bounding box
  // Scratch of build(), kept to reuse its capacity.
  std::vector<Point> gridded_, unhashable_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> slot_of_;
};

inline bool HashGrid::nearestWithin(float x, float y, float radius, int& index,
                                    float& sqr_distance) const {
  if (!(radius > 0)) return false;  // also rejects NaN
  bool found = false;
  float best_d2 = radius * radius;
  int best_id = 0;
  const auto consider = [&](std::size_t j) {
    const float dx = xs_[j] - x, dy = ys_[j] - y;
    const float d2 = dx * dx + dy * dy;
    if (d2 < best_d2 || (d2 == best_d2 && (!found || ids_[j] < best_id))) {
      found = true;
      best_d2 = d2;
      best_id = ids_[j];
    }
  };
  const auto scan = [&](const Slot* s) {
    if (s)
      for (std::size_t j = s->begin; j < s->end; ++j) consider(j);
  };
  if (nearestWithinQuadrant(x, y, radius, consider, [&] { return best_d2; })) {
    if (found) {
      index = best_id;
      sqr_distance = best_d2;
    }
    return found;
  }
  std::int64_t x0, x1, y0, y1, qcx = 0, qcy = 0;
  switch (discCells(x, y, radius, x0, x1, y0, y1)) {
    case Cells::kNone:
      for (std::size_t j = num_gridded_; j < ids_.size(); ++j) consider(j);
      break;
    case Cells::kAll:
      for (std::size_t j = 0; j < ids_.size(); ++j) consider(j);
      break;
    case Cells::kBox: {
      for (std::size_t j = num_gridded_; j < ids_.size(); ++j) consider(j);
      // The query's own cell first: on dense clouds its nearest point lets the bound below
      // skip most other cells (a 2 m disc on a filtered scan holds ~100 points).
      const bool own =
          cellOf(x, qcx) && cellOf(y, qcy) && qcx >= x0 && qcx <= x1 && qcy >= y0 && qcy <= y1;
      if (own) scan(findCell(qcx, qcy));
      for (std::int64_t cx = x0; cx <= x1; ++cx)
        for (std::int64_t cy = y0; cy <= y1; ++cy) {
          if (own && cx == qcx && cy == qcy) continue;
          if (cellBoundSqr(x, y, cx, cy) > best_d2) continue;  // nothing there can win
          scan(findCell(cx, cy));
        }
      break;
    }
  }
  if (found) {
    index = best_id;
    sqr_distance = best_d2;
  }
  return found;
}

}  // namespace cfear
