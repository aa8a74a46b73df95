#include "cfear/features/grid_features.h"

#include <algorithm>
#include <cmath>

#include "cfear/error.h"
#include "features/param_bounds.h"

namespace cfear {

void validateSurfaceFeatureParams(const SurfaceFeatureParams& p) {
  bounds::requireWithin(p.grid_resolution_m, bounds::kGridResolution, "grid_resolution_m");
  bounds::requireWithin(p.min_points_per_cell, bounds::kMinPointsPerCell, "min_points_per_cell");
  bounds::requireWithin(p.intensity_offset, bounds::kIntensityOffset, "intensity_offset");
  bounds::requireWithin(p.max_condition, bounds::kMaxCondition, "max_condition");
  bounds::requireWithin(p.min_eigen_product, bounds::kMinEigenProduct, "min_eigen_product");
}

void GridFeatureExtractor::extract(const RadarPoints& points, const SurfaceFeatureParams& params,
                                   std::vector<SurfaceFeature>& features,
                                   const Eigen::Vector2d& sensor) {
  features.clear();
  validateSurfaceFeatureParams(params);
  const double r = params.grid_resolution_m;
  // One hash grid of cell size r serves both steps: its cells are the voxel grid's cells, and
  // it finds each centroid's neighbours.
  finite_.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RadarPoint& p = points[i];
    if (std::isfinite(p.x_m) && std::isfinite(p.y_m))
      finite_.push_back({p.x_m, p.y_m, static_cast<int>(i)});
  }
  grid_.setCellSize(static_cast<float>(r));
  grid_.build(finite_);
  // 1. Voxel-grid centroids (unweighted, as pcl::VoxelGrid computes them), cell by cell in
  //    the order of the cell key (the two 32-bit cell coordinates side by side, as a signed
  //    64-bit number), so that the features come out in a fixed order.
  grid_.cells(cells_);
  const auto key = [](const HashGrid::Cell& c) {
    return static_cast<std::int64_t>(
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.cx)) << 32) |
        static_cast<std::uint32_t>(c.cy));
  };
  std::sort(cells_.begin(), cells_.end(),
            [&](const HashGrid::Cell& a, const HashGrid::Cell& b) { return key(a) < key(b); });
  // 2. For each centroid, every point within r of it; 3. the weighted statistics of those
  //    points.
  SurfaceFeature feature;
  for (const HashGrid::Cell& cell : cells_) {
    double sx = 0, sy = 0;
    for (std::uint32_t j = cell.begin; j < cell.end; ++j)
      sx += grid_.entryX(j), sy += grid_.entryY(j);
    const double n = static_cast<double>(cell.end - cell.begin);
    const float cx = static_cast<float>(sx / n), cy = static_cast<float>(sy / n);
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
