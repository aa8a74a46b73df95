#pragma once
// Data association (docs/method.md, step 4): each current surface point, moved by the
// current estimate, to its nearest surface point in each keyframe within the association
// radius, at most one per keyframe, kept only if the normals agree within the gate; each
// pair with its weight (correspondence_weight.h).
#include <Eigen/Core>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/registration/correspondence.h"
#include "cfear/registration/keyframe_view.h"
#include "cfear/registration/registration_params.h"

namespace cfear {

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

// What the associations of one registration learnt about each (source point, keyframe)
// query, for the next association of the same registration: between outer iterations the
// estimate moves by centimetres, so most queries land where they landed before. A query then
// needs no search when its last nearest feature is still nearer than that feature's listed
// neighbours (FeatureIndex::NeighbourLists), or when its disc lies inside one known to hold no
// feature. Either answer is the one the search would give, bit for bit.
struct AssociationMemory {
  struct Query {
    float x_m, y_m;  // the query point in the keyframe's frame
    float empty_m;   // no feature lies nearer to it than this
    int nearest;     // the feature nearest to it; -1: unknown
  };
  std::vector<Query> queries;                // [source point * keyframes + keyframe]
  std::size_t keyframes = 0;                 // 0: nothing known (the first association)
  std::size_t searched = 0, remembered = 0;  // queries answered each way, for tests and tuning
  void forget() { keyframes = 0; }
};

// `x` = (t_x, t_y, yaw) is the current estimate of T_world_scan; `*targets[k]` are keyframe
// k's surface points in the world (targetFeaturesInWorld). With `memory`, earlier answers of
// the same source and keyframes answer what they can (forget() it for new ones).
void associate(const std::vector<SurfaceFeature>& source,
               const std::vector<KeyframeView>& keyframes,
               const std::vector<const std::vector<TargetFeature>*>& targets,
               const Eigen::Vector3d& x, double radius_m, const RegistrationParams& params,
               Association& out, AssociationMemory* memory = nullptr);

}  // namespace cfear
