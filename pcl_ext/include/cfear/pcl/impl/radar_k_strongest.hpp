#pragma once
#include <cmath>
#include <type_traits>

#include "cfear/pcl/impl/point_fields.hpp"
#include "cfear/pcl/radar_k_strongest.h"

namespace cfear {
namespace detail {

// Point types with a time_offset_s field get the azimuth time; others (PointXYZI) do not.
template <typename PointT>
void setRadarPoint(PointT& p, float x, float y, float intensity, float time_offset_s) {
  p.x = x;
  p.y = y;
  p.z = 0.0f;
  p.intensity = intensity;
  if constexpr (HasTimeOffset<PointT>::value) p.time_offset_s = time_offset_s;
  (void)time_offset_s;
}

}  // namespace detail

template <typename PointT>
void RadarKStrongestFilter<PointT>::filterScan(const PolarScan& scan, PointCloud& output) const {
  RadarPoints points;
  kStrongestPoints(scan, params_, points);
  output.clear();
  output.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    detail::setRadarPoint(output[i], points[i].x_m, points[i].y_m, points[i].intensity,
                          points[i].time_offset_s);
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
  output.header.stamp = static_cast<std::uint64_t>(scan.timestamp_us);  // PCL stamps are us
}

template <typename PointT>
void RadarKStrongestFilter<PointT>::applyFilter(pcl::Indices& indices) {
  indices.clear();
  removed_indices_->clear();
  const PointCloud& cloud = *input_;
  if (!cloud.isOrganized()) {
    PCL_ERROR(
        "[cfear::RadarKStrongestFilter] input must be an organized polar cloud "
        "(height = azimuths, width = range bins)\n");
    return;
  }
  const int width = static_cast<int>(cloud.width);
  // Only points listed in indices_ take part (PCLBase convention).
  std::vector<char> allowed(cloud.size(), 0);
  for (const auto idx : *indices_) allowed[idx] = 1;
  const float min_range_sq = static_cast<float>(params_.min_distance_m * params_.min_distance_m);
  std::vector<char> keep(cloud.size(), 0);
  TopKBins<float> top(params_.k);
  std::vector<int> bins;
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * width;
    kStrongestInRow<float>([&](int b) { return cloud[base + b].intensity; },
                           [&](int b) {
                             const PointT& p = cloud[base + b];
                             return allowed[base + b] && std::isfinite(p.x) && std::isfinite(p.y) &&
                                    std::isfinite(p.intensity) &&
                                    p.x * p.x + p.y * p.y >= min_range_sq;
                           },
                           0, width, static_cast<float>(params_.z_min), top);
    top.binsAscending(bins);
    for (int b : bins) keep[base + b] = 1;
  }
  for (const auto idx : *indices_) {
    if (static_cast<bool>(keep[idx]) != negative_)
      indices.push_back(idx);
    else if (extract_removed_indices_)
      removed_indices_->push_back(idx);
  }
}

}  // namespace cfear
