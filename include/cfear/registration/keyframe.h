#pragma once
// A keyframe as the odometry keeps it (docs/method.md, step 6): its surface points in its own
// frame, its fixed pose, and a hash grid over the surface points' means for the association
// (the 2024 paper's hash table in place of the k-d tree). Built once when the scan becomes a
// keyframe; every later registration only reads it through view().
#include <vector>

#include "cfear/features/hash_grid.h"
#include "cfear/registration/keyframe_view.h"

namespace cfear {

// The FeatureIndex of the odometry: a HashGrid over the means.
class HashGridFeatureIndex : public FeatureIndex {
 public:
  // Cells of `cell_size_m`: about the largest association radius, so a query reads 2x2 to
  // 3x3 cells.
  HashGridFeatureIndex(const std::vector<SurfaceFeature>& features, double cell_size_m);
  bool nearestWithin(float x, float y, float radius, int& index,
                     float& sqr_distance) const override {
    return grid_.nearestWithin(x, y, radius, index, sqr_distance);
  }

 private:
  HashGrid grid_;
};

class Keyframe {
 public:
  Keyframe(std::vector<SurfaceFeature> features, const Se2& pose, double grid_cell_m);
  Keyframe(const Keyframe&) = delete;  // view() points into it
  Keyframe& operator=(const Keyframe&) = delete;
  KeyframeView view() const { return {&features_, pose_, &index_}; }
  const std::vector<SurfaceFeature>& features() const { return features_; }
  const Se2& pose() const { return pose_; }

 private:
  std::vector<SurfaceFeature> features_;
  Se2 pose_;
  HashGridFeatureIndex index_;
};

}  // namespace cfear
