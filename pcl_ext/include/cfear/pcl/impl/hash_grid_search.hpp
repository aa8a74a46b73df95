#pragma once
// Template bodies of cfear::HashGridSearch (see hash_grid_search.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cfear/pcl/hash_grid_search.h"

namespace cfear {

template <typename PointT>
HashGridSearch<PointT>::HashGridSearch(double cell_size_m, bool sorted_results)
    : Base("HashGridSearch", sorted_results) {
  setCellSize(cell_size_m);
}

template <typename PointT>
void HashGridSearch<PointT>::setCellSize(double cell_size_m) {
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("HashGridSearch: cell size must be positive and finite, got " +
                                std::to_string(cell_size_m));
  cell_size_m_ = cell_size_m;
  inv_cell_ = 1.0 / cell_size_m;
  if (input_) build();
}

template <typename PointT>
void HashGridSearch<PointT>::setInputCloud(const PointCloudConstPtr& cloud,
                                           const IndicesConstPtr& indices) {
  Base::setInputCloud(cloud, indices);
  build();
}

// Two passes, O(n): count points per cell while hashing, then scatter each point to its
// cell's range (a counting sort by cell).
template <typename PointT>
void HashGridSearch<PointT>::build() {
  xs_.clear();
  ys_.clear();
  ids_.clear();
  slots_.clear();
  num_gridded_ = num_cells_ = 0;
  min_cx_ = min_cy_ = std::numeric_limits<std::int64_t>::max();
  max_cx_ = max_cy_ = std::numeric_limits<std::int64_t>::min();
  if (!input_) {
    min_cx_ = min_cy_ = 0;
    max_cx_ = max_cy_ = -1;
    return;
  }
  const PointCloud& cloud = *input_;
  const std::size_t candidates = indices_ ? indices_->size() : cloud.size();
  std::vector<pcl::index_t> gridded, unhashable;
  std::vector<std::uint64_t> keys;
  gridded.reserve(candidates);
  keys.reserve(candidates);
  double extent_m = 0;
  for (std::size_t t = 0; t < candidates; ++t) {
    const pcl::index_t id = indices_ ? (*indices_)[t] : static_cast<pcl::index_t>(t);
    if (id < 0 || static_cast<std::size_t>(id) >= cloud.size()) continue;
    const PointT& p = cloud[id];
    if (!pcl::isFinite(p)) continue;
    std::int64_t cx, cy;
    if (!cellOf(p.x, cx) || !cellOf(p.y, cy)) {
      unhashable.push_back(id);
      continue;
    }
    gridded.push_back(id);
    keys.push_back(keyOf(cx, cy));
    min_cx_ = std::min(min_cx_, cx);
    max_cx_ = std::max(max_cx_, cx);
    min_cy_ = std::min(min_cy_, cy);
    max_cy_ = std::max(max_cy_, cy);
    extent_m = std::max(
        {extent_m, std::fabs(static_cast<double>(p.x)), std::fabs(static_cast<double>(p.y))});
  }
  if (gridded.empty()) {
    min_cx_ = min_cy_ = 0;
    max_cx_ = max_cy_ = -1;
  }
  // Cell assignment rounds floor(x / cell) within ~1e-16 relative: this covers it.
  slack_m_ = 1e-9 * (extent_m + cell_size_m_);

  std::size_t capacity = 16;
  int bits = 4;
  while (capacity < 2 * gridded.size()) {
    capacity <<= 1;
    ++bits;
  }
  slots_.assign(capacity, Slot{kEmptyKey, 0, 0});
  slot_mask_ = capacity - 1;
  slot_shift_ = 64 - bits;
  std::vector<std::uint32_t> slot_of(gridded.size());
  for (std::size_t i = 0; i < gridded.size(); ++i) {
    std::size_t s = slotOf(keys[i]);
    while (slots_[s].key != keys[i] && slots_[s].key != kEmptyKey) s = (s + 1) & slot_mask_;
    if (slots_[s].key == kEmptyKey) {
      slots_[s].key = keys[i];
      ++num_cells_;
    }
    ++slots_[s].end;  // a count until the prefix sums below
    slot_of[i] = static_cast<std::uint32_t>(s);
  }
  std::uint32_t offset = 0;
  for (Slot& s : slots_) {
    if (s.key == kEmptyKey) continue;
    const std::uint32_t count = s.end;
    s.begin = s.end = offset;  // `end` is now the write cursor
    offset += count;
  }
  num_gridded_ = gridded.size();
  const std::size_t total = num_gridded_ + unhashable.size();
  xs_.resize(total);
  ys_.resize(total);
  ids_.resize(total);
  for (std::size_t i = 0; i < num_gridded_; ++i) {
    const std::uint32_t pos = slots_[slot_of[i]].end++;
    xs_[pos] = cloud[gridded[i]].x;
    ys_[pos] = cloud[gridded[i]].y;
    ids_[pos] = gridded[i];
  }
  for (std::size_t i = 0; i < unhashable.size(); ++i) {
    xs_[num_gridded_ + i] = cloud[unhashable[i]].x;
    ys_[num_gridded_ + i] = cloud[unhashable[i]].y;
    ids_[num_gridded_ + i] = unhashable[i];
  }
}

template <typename PointT>
void HashGridSearch<PointT>::offer(std::size_t j, float qx, float qy, std::size_t k,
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

template <typename PointT>
bool HashGridSearch<PointT>::ringSearch(float qx, float qy, std::int64_t qcx, std::int64_t qcy,
                                        std::size_t k, std::vector<Neighbour>& heap) const {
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

template <typename PointT>
int HashGridSearch<PointT>::nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                                           std::vector<float>& k_sqr_distances) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (k <= 0 || ids_.empty() || !std::isfinite(point.x) || !std::isfinite(point.y)) return 0;
  const float qx = point.x, qy = point.y;
  const std::size_t kk = std::min(static_cast<std::size_t>(k), ids_.size());
  std::vector<Neighbour> heap;
  heap.reserve(kk);
  std::int64_t qcx = 0, qcy = 0;
  const bool use_grid = kk < ids_.size() && num_gridded_ > 0 && cellOf(qx, qcx) && cellOf(qy, qcy);
  if (!use_grid || !ringSearch(qx, qy, qcx, qcy, kk, heap)) {
    heap.clear();
    for (std::size_t j = 0; j < ids_.size(); ++j) offer(j, qx, qy, kk, heap);
  }
  std::sort_heap(heap.begin(), heap.end());
  k_indices.resize(heap.size());
  k_sqr_distances.resize(heap.size());
  for (std::size_t i = 0; i < heap.size(); ++i) {
    k_indices[i] = heap[i].index;
    k_sqr_distances[i] = heap[i].sqr_distance;
  }
  return static_cast<int>(heap.size());
}

template <typename PointT>
int HashGridSearch<PointT>::radiusSearch(const PointT& point, double radius,
                                         pcl::Indices& k_indices,
                                         std::vector<float>& k_sqr_distances,
                                         unsigned int max_nn) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (ids_.empty() || !(radius > 0) || !std::isfinite(point.x) || !std::isfinite(point.y)) return 0;
  const float qx = point.x, qy = point.y;
  const double r2 = radius * radius;
  std::vector<Neighbour> found;
  visitDisc(qx, qy, radius, [&](std::size_t j) {
    const float dx = xs_[j] - qx, dy = ys_[j] - qy;
    const float d2 = dx * dx + dy * dy;
    if (d2 <= r2) found.push_back({d2, ids_[j]});
  });
  if (max_nn > 0 && found.size() > max_nn) {
    std::nth_element(found.begin(), found.begin() + (max_nn - 1), found.end());
    found.resize(max_nn);
  }
  if (sorted_results_) std::sort(found.begin(), found.end());
  k_indices.resize(found.size());
  k_sqr_distances.resize(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    k_indices[i] = found[i].index;
    k_sqr_distances[i] = found[i].sqr_distance;
  }
  return static_cast<int>(found.size());
}

}  // namespace cfear
