#include "cfear/features/grid_features.h"

#include <algorithm>
#include <cmath>

namespace cfear {

void GridFeatureExtractor::extract(const RadarPoints& points, const SurfaceFeatureParams& params,
                                   std::vector<SurfaceFeature>& features,
                                   const Eigen::Vector2d& sensor) {
  features.clear();
  const double r = params.grid_resolution_m;
  // 1. Voxel-grid centroids (unweighted, as pcl::VoxelGrid computes them): sort the finite
  //    points by cell and average each run.
  keyed_.clear();
  finite_.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RadarPoint& p = points[i];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) continue;
    finite_.push_back({p.x_m, p.y_m, static_cast<int>(i)});
    const auto cx = static_cast<std::int64_t>(std::floor(p.x_m / r));
    const auto cy = static_cast<std::int64_t>(std::floor(p.y_m / r));
    // Cell key: the two 32-bit cell coordinates side by side (unsigned, so no UB on negatives).
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
                              static_cast<std::uint32_t>(cy);
    keyed_.push_back({static_cast<std::int64_t>(key), p.x_m, p.y_m});
  }
  std::sort(keyed_.begin(), keyed_.end(),
            [](const Keyed& a, const Keyed& b) { return a.key < b.key; });

  // 2. For each centroid, every point within r of it, found in a hash grid of cell size r;
  //    3. the weighted statistics of those points.
  grid_.setCellSize(static_cast<float>(r));
  grid_.build(finite_);
  SurfaceFeature feature;
  for (std::size_t i = 0; i < keyed_.size();) {
    double sx = 0, sy = 0;
    std::size_t j = i;
    for (; j < keyed_.size() && keyed_[j].key == keyed_[i].key; ++j)
      sx += keyed_[j].x_m, sy += keyed_[j].y_m;
    const double n = static_cast<double>(j - i);
    const float cx = static_cast<float>(sx / n), cy = static_cast<float>(sy / n);
    i = j;
    accumulator_.clear();
    grid_.forEachWithin(cx, cy, static_cast<float>(r), [&](int idx, float) {
      const RadarPoint& p = points[idx];
      accumulator_.add(p.x_m, p.y_m, p.intensity);
    });
    if (accumulator_.evaluate(params, sensor, feature)) features.push_back(feature);
  }
}

std::vector<SurfaceFeature> gridSurfaceFeatures(const RadarPoints& points,
                                                const SurfaceFeatureParams& params) {
  GridFeatureExtractor extractor;
  std::vector<SurfaceFeature> features;
  extractor.extract(points, params, features);
  return features;
}

}  // namespace cfear
