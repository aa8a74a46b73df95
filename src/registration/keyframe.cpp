#include "cfear/registration/keyframe.h"

namespace cfear {

HashGridFeatureIndex::HashGridFeatureIndex(const std::vector<SurfaceFeature>& features,
                                           double cell_size_m)
    : grid_(cell_size_m) {
  std::vector<HashGrid::Point> means;
  means.reserve(features.size());
  for (std::size_t i = 0; i < features.size(); ++i)
    means.push_back({static_cast<float>(features[i].mean.x()),
                     static_cast<float>(features[i].mean.y()), static_cast<int>(i)});
  grid_.build(means);
}

Keyframe::Keyframe(std::vector<SurfaceFeature> features, const Se2& pose, double grid_cell_m)
    : features_(std::move(features)), pose_(pose), index_(features_, grid_cell_m) {}

}  // namespace cfear
