#pragma once
#include <cmath>

#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/impl/point_fields.hpp"

namespace cfear {

template <typename PointIn, typename PointOut>
void GridNormalEstimation<PointIn, PointOut>::compute(std::vector<SurfaceFeature>& features) {
  features.clear();
  if (!initCompute()) return;
  SurfaceFeatureParams params = params_;
  if constexpr (!detail::HasIntensity<PointIn>::value) params.intensity_weighting = false;
  points_.clear();
  for (const auto idx : *indices_) {
    const PointIn& p = (*input_)[idx];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    float intensity = 0.0f;
    if constexpr (detail::HasIntensity<PointIn>::value) intensity = p.intensity;
    points_.push_back({p.x, p.y, intensity, 0.0f});
  }
  extractor_.extract(points_, params, features, sensor_);
  deinitCompute();
}

template <typename PointIn, typename PointOut>
void GridNormalEstimation<PointIn, PointOut>::compute(PointCloudOut& output) {
  output.clear();
  output.header = input_ ? input_->header : pcl::PCLHeader();
  compute(features_);
  output.resize(features_.size());
  for (std::size_t i = 0; i < features_.size(); ++i) toPointSurface(features_[i], output[i]);
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
}

}  // namespace cfear
