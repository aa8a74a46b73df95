#pragma once
// Data association (docs/method.md, step 4): each current surface point, moved by the
// current estimate, to its nearest surface point in each keyframe within the association
// radius, at most one per keyframe, kept only if the normals agree within the gate; each
// pair with its weight (correspondence_weight.h).
#include <Eigen/Core>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/registration/keyframe_view.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

struct Correspondence {
  int source, keyframe, target;  // indices into the source, the keyframes, their features
};

// A correspondence with everything the cost needs, precomputed in the world frame.
struct ResidualTerm {
  Eigen::Vector2d source_mean;    // mu_s in the scan frame
  Eigen::Vector2d target_mean;    // mu_t in the world
  Eigen::Vector2d target_normal;  // n_t in the world (P2L)
  Eigen::Matrix2d information;    // P2D: (lambda I + C_t^w)^-1; otherwise I
  double weight;
};

struct Association {
  std::vector<ResidualTerm> terms;
  std::vector<Correspondence> matches;                       // one per term, same order
  Eigen::Matrix2d normal_scatter = Eigen::Matrix2d::Zero();  // sum of n_t n_t^T (degeneracy.h)
  void clear();
};

// `x` = (t_x, t_y, yaw) is the current estimate of T_world_scan; `*targets[k]` are keyframe
// k's surface points in the world (targetFeaturesInWorld).
void associate(const std::vector<SurfaceFeature>& source,
               const std::vector<KeyframeView>& keyframes,
               const std::vector<const std::vector<TargetFeature>*>& targets,
               const Eigen::Vector3d& x, double radius_m, const RegistrationParams& params,
               Association& out);

}  // namespace cfear
