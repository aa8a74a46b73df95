#pragma once
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/hash_grid_search.h"
#include "cfear/pcl/impl/point_fields.hpp"

namespace cfear {
namespace detail {

template <typename PointT>
double intensityOf(const PointT& p) {
  if constexpr (HasIntensity<PointT>::value)
    return p.intensity;
  else
    return 0.0;
}

}  // namespace detail

template <typename PointIn, typename PointOut>
void GridNormalEstimation<PointIn, PointOut>::compute(PointCloudOut& output) {
  output.clear();
  output.header = input_ ? input_->header : pcl::PCLHeader();
  if (!initCompute()) return;
  SurfaceFeatureParams params = params_;
  if constexpr (!detail::HasIntensity<PointIn>::value) params.intensity_weighting = false;
  const double r = params.resolution_m;

  // 1. Voxel-grid centroids (unweighted, as pcl::VoxelGrid computes them): sort the finite
  //    points by cell and average each run.
  struct Keyed {
    std::int64_t key;
    float x, y;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(indices_->size());
  pcl::Indices finite;
  finite.reserve(indices_->size());
  for (const auto idx : *indices_) {
    const PointIn& p = (*input_)[idx];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    finite.push_back(idx);
    const auto cx = static_cast<std::int64_t>(std::floor(p.x / r)),
               cy = static_cast<std::int64_t>(std::floor(p.y / r));
    // Cell key: the two 32-bit cell coordinates side by side (unsigned, so no UB on negatives).
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
                              static_cast<std::uint32_t>(cy);
    keyed.push_back({static_cast<std::int64_t>(key), p.x, p.y});
  }
  std::sort(keyed.begin(), keyed.end(),
            [](const Keyed& a, const Keyed& b) { return a.key < b.key; });

  // 2. For each centroid, every point within r of it (cells overlap), found in a hash grid
  //    of cell size r; 3. the weighted statistics of those points.
  pcl::IndicesPtr finite_ptr(new pcl::Indices(std::move(finite)));
  HashGridSearch<PointIn> grid(static_cast<float>(r));
  grid.setInputCloud(input_, finite_ptr);
  SurfaceFeature feature;
  for (std::size_t i = 0; i < keyed.size();) {
    double sx = 0, sy = 0;
    std::size_t j = i;
    for (; j < keyed.size() && keyed[j].key == keyed[i].key; ++j)
      sx += keyed[j].x, sy += keyed[j].y;
    const double n = static_cast<double>(j - i);
    const float cx = static_cast<float>(sx / n), cy = static_cast<float>(sy / n);
    i = j;
    accumulator_.clear();
    grid.forEachWithin(cx, cy, static_cast<float>(r), [&](int idx, float) {
      const PointIn& p = (*input_)[idx];
      accumulator_.add(p.x, p.y, detail::intensityOf(p));
    });
    if (!accumulator_.evaluate(params, sensor_, feature)) continue;
    PointOut out;
    toPointSurface(feature, out);
    output.push_back(out);
  }
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
  deinitCompute();
}

}  // namespace cfear
