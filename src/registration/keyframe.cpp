#include "cfear/registration/keyframe.h"

#include <algorithm>
#include <cmath>

namespace cfear {

HashGridFeatureIndex::HashGridFeatureIndex(const std::vector<SurfaceFeature>& features,
                                           double cell_size_m)
    : grid_(cell_size_m) {
  rebuild(features, cell_size_m);
}

void HashGridFeatureIndex::rebuild(const std::vector<SurfaceFeature>& features,
                                   double cell_size_m) {
  means_.clear();
  for (std::size_t i = 0; i < features.size(); ++i)
    means_.push_back({static_cast<float>(features[i].mean.x()),
                      static_cast<float>(features[i].mean.y()), static_cast<int>(i)});
  grid_.setCellSize(cell_size_m);
  grid_.build(means_);
  // Each mean's neighbours within half a cell, nearest first (ties by index). Distances are
  // in double from the float positions, stored 1e-6 low: lower bounds, as the association's
  // test needs (association.cpp).
  reach_m_ = static_cast<float>(0.5 * cell_size_m);
  x_m_.resize(means_.size());
  y_m_.resize(means_.size());
  begin_.resize(means_.size() + 1);
  others_.clear();
  distance_m_.clear();
  for (const HashGrid::Point& p : means_) {
    x_m_[p.index] = p.x_m;
    y_m_[p.index] = p.y_m;
  }
  for (std::size_t j = 0; j < means_.size(); ++j) {
    begin_[j] = static_cast<std::uint32_t>(others_.size());
    const HashGrid::Point& p = means_[j];
    list_.clear();
    grid_.forEachWithin(p.x_m, p.y_m, reach_m_, [&](int other, float) {
      if (other == p.index) return;
      const double dx = static_cast<double>(means_[other].x_m) - p.x_m;
      const double dy = static_cast<double>(means_[other].y_m) - p.y_m;
      list_.push_back({static_cast<float>(std::sqrt(dx * dx + dy * dy) * (1 - 1e-6)), other});
    });
    std::sort(list_.begin(), list_.end());
    for (const auto& [distance_m, other] : list_) {
      others_.push_back(other);
      distance_m_.push_back(distance_m);
    }
  }
  begin_[means_.size()] = static_cast<std::uint32_t>(others_.size());
}

Keyframe::Keyframe(std::vector<SurfaceFeature> features, const Se2& pose, double grid_cell_m)
    : features_(std::move(features)), pose_(pose), index_(features_, grid_cell_m) {}

double keyframeGridCell_m(const RegistrationParams& params) {
  return 2.1 * std::max({params.first_radius_m, params.radius_m, params.fine_radius_m});
}

Keyframe::Keyframe(const std::vector<SurfaceFeature>& features, const Se2& pose,
                   const RegistrationParams& params)
    : features_(features), pose_(pose), index_(features_, keyframeGridCell_m(params)) {
  targetFeaturesInWorld(view(), params, targets_);
  has_targets_ = true;
}

void Keyframe::rebuild(const std::vector<SurfaceFeature>& features, const Se2& pose,
                       const RegistrationParams& params) {
  // Half again as much room when it must grow: recycled keyframes then stop allocating.
  if (features_.capacity() < features.size()) features_.reserve(features.size() * 3 / 2);
  features_.assign(features.begin(), features.end());
  pose_ = pose;
  index_.rebuild(features_, keyframeGridCell_m(params));
  has_targets_ = false;
  targetFeaturesInWorld(view(), params, targets_);
  has_targets_ = true;
}

}  // namespace cfear
