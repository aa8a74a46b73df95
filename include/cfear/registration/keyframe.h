#pragma once
// A keyframe as the odometry keeps it (docs/method.md, step 6): its surface points in its own
// frame, its fixed pose, and a hash grid over the surface points' means for the association
// (the 2024 paper's hash table in place of the k-d tree). Built once when the scan becomes a
// keyframe; every later registration only reads it through view().
#include <cstdint>
#include <utility>
#include <vector>

#include "cfear/features/hash_grid.h"
#include "cfear/registration/keyframe_view.h"

namespace cfear {

// The FeatureIndex of the odometry: a HashGrid over the means.
class HashGridFeatureIndex : public FeatureIndex {
 public:
  // Cells of `cell_size_m`: at least twice the largest association radius, so that a query
  // reads 2 x 2 cells (HashGrid::nearestWithin).
  HashGridFeatureIndex(const std::vector<SurfaceFeature>& features, double cell_size_m);
  // Replaces the indexed features, reusing the grid's buffers.
  void rebuild(const std::vector<SurfaceFeature>& features, double cell_size_m);
  bool nearestWithin(float x, float y, float radius, int& index,
                     float& sqr_distance) const override {
    return grid_.nearestWithin(x, y, radius, index, sqr_distance);
  }
  // Neighbours within half a cell (about the widest association radius): enough for the
  // matches of the later, narrower association stages.
  NeighbourLists neighbourLists() const override {
    return {x_m_.data(), y_m_.data(), begin_.data(), others_.data(), distance_m_.data(), reach_m_};
  }

 private:
  HashGrid grid_;
  std::vector<HashGrid::Point> means_;
  std::vector<float> x_m_, y_m_;      // by feature
  std::vector<std::uint32_t> begin_;  // by feature, and one past the last
  std::vector<int> others_;           // the neighbour lists, one after the other
  std::vector<float> distance_m_;     // beside others_
  float reach_m_ = 0;
  std::vector<std::pair<float, int>> list_;  // one list while it is sorted
};

// The hash grid's cell for keyframes registered with `params`: a little over twice the widest
// association radius (the fast path needs the disc, with its rounding slack, strictly inside
// half a cell), so that every query reads the 2 x 2 cells around its quarter of a cell
// (HashGrid::nearestWithin's fast path).
double keyframeGridCell_m(const RegistrationParams& params);

class Keyframe {
 public:
  // The registration computes the world-frame targets at every call.
  Keyframe(std::vector<SurfaceFeature> features, const Se2& pose, double grid_cell_m);
  // Also keeps the targets for `params` (KeyframeView::targets), computed here once, and a
  // hash grid of cells twice the widest association radius.
  Keyframe(const std::vector<SurfaceFeature>& features, const Se2& pose,
           const RegistrationParams& params);
  Keyframe(const Keyframe&) = delete;  // view() points into it
  Keyframe& operator=(const Keyframe&) = delete;
  // Makes this the keyframe the second constructor makes, in the buffers it already has: the
  // odometry recycles the keyframe leaving the FIFO, so a new one allocates nothing once warm.
  void rebuild(const std::vector<SurfaceFeature>& features, const Se2& pose,
               const RegistrationParams& params);
  KeyframeView view() const {
    return {&features_, pose_, &index_, has_targets_ ? &targets_ : nullptr};
  }
  const std::vector<SurfaceFeature>& features() const { return features_; }
  const Se2& pose() const { return pose_; }

 private:
  std::vector<SurfaceFeature> features_;
  Se2 pose_;
  HashGridFeatureIndex index_;
  std::vector<TargetFeature> targets_;
  bool has_targets_ = false;
};

}  // namespace cfear
