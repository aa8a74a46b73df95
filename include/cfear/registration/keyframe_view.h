#pragma once
// A keyframe as the registration sees it (docs/method.md, step 4): its surface points in its
// own frame, its fixed pose in the world, and an index over the surface points' means. The
// keyframe's owner keeps all three; the registration only reads them.
#include <cstdint>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pose.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

// The nearest surface point within a radius, in the keyframe's own frame: the hash grid
// (cfear::HashGrid) in the odometry, FLANN's k-d tree as an option of the PCL class.
class FeatureIndex {
 public:
  virtual ~FeatureIndex() = default;
  virtual bool nearestWithin(float x, float y, float radius, int& index,
                             float& sqr_distance) const = 0;

  // For an index that can tell: each indexed point's position as the index compares it (float,
  // the keyframe's frame) and every other point within reach_m of it, nearest first, with
  // lower bounds of their distances. A point j is a query's nearest when no listed neighbour
  // within twice the query's distance to j is nearer (and twice that distance is within
  // reach), so the association answers a query near its last answer with a few distance
  // computations instead of a search (association.h). begin null: every query searches.
  struct NeighbourLists {
    const float* x_m = nullptr;
    const float* y_m = nullptr;
    const std::uint32_t* begin = nullptr;  // point j's neighbours: [begin[j], begin[j + 1])
    const int* neighbour = nullptr;
    const float* distance_m = nullptr;
    float reach_m = 0;
  };
  virtual NeighbourLists neighbourLists() const { return {}; }
};

// A keyframe surface point moved into the world frame, with what the cost needs of it: the
// mean and normal rotated by the keyframe pose, and the information matrix of P2D,
// (lambda I + R_k C R_k^T)^-1 (docs/method.md, eq. M6); the identity for P2P and P2L.
struct TargetFeature {
  Eigen::Vector2d mean, normal;
  Eigen::Matrix2d information;
};
struct KeyframeView {
  const std::vector<SurfaceFeature>* features;  // in the keyframe's frame
  Se2 pose;                                     // T_world_keyframe, fixed
  const FeatureIndex* index;                    // over the features' means
  // The features as targetFeaturesInWorld gives them for the registration's parameters, if
  // the owner keeps them: the keyframe pose is fixed, so the odometry computes them once when
  // the scan becomes a keyframe instead of at every registration. Null: computed per call.
  const std::vector<TargetFeature>* targets = nullptr;
};

void targetFeaturesInWorld(const KeyframeView& keyframe, const RegistrationParams& params,
                           std::vector<TargetFeature>& out);

}  // namespace cfear
