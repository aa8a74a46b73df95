#include "cfear/registration/keyframe.h"

#include <algorithm>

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
}

Keyframe::Keyframe(std::vector<SurfaceFeature> features, const Se2& pose, double grid_cell_m)
    : features_(std::move(features)), pose_(pose), index_(features_, grid_cell_m) {}

namespace {

// Cells a little over twice the widest association radius (the fast path needs the disc, with
// its rounding slack, strictly inside half a cell): every query of the registration reads the
// 2 x 2 cells around its quarter of a cell (HashGrid::nearestWithin's fast path).
double keyframeCell_m(const RegistrationParams& params) {
  return 2.1 * std::max({params.first_radius_m, params.radius_m, params.fine_radius_m});
}

}  // namespace

Keyframe::Keyframe(const std::vector<SurfaceFeature>& features, const Se2& pose,
                   const RegistrationParams& params)
    : features_(features), pose_(pose), index_(features_, keyframeCell_m(params)) {
  targetFeaturesInWorld(view(), params, targets_);
  has_targets_ = true;
}

void Keyframe::rebuild(const std::vector<SurfaceFeature>& features, const Se2& pose,
                       const RegistrationParams& params) {
  // Half again as much room when it must grow: recycled keyframes then stop allocating.
  if (features_.capacity() < features.size()) features_.reserve(features.size() * 3 / 2);
  features_.assign(features.begin(), features.end());
  pose_ = pose;
  index_.rebuild(features_, keyframeCell_m(params));
  has_targets_ = false;
  targetFeaturesInWorld(view(), params, targets_);
  has_targets_ = true;
}

}  // namespace cfear
