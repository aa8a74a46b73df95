#include "cfear/registration/association.h"

#include <cmath>

#include "cfear/registration/correspondence_weight.h"

namespace cfear {

void Association::clear() {
  terms.clear();
  matches.clear();
  normal_scatter.setZero();
}

void associate(const std::vector<SurfaceFeature>& source,
               const std::vector<KeyframeView>& keyframes,
               const std::vector<const std::vector<TargetFeature>*>& targets,
               const Eigen::Vector3d& x, double radius_m, const RegistrationParams& params,
               Association& out) {
  out.clear();
  const double cos_gate = std::cos(params.normal_gate_deg * M_PI / 180.0);
  const Eigen::Matrix2d R = Se2{0, 0, x(2)}.rotation();
  // Each keyframe's inverse rotation once per association, not once per query.
  constexpr std::size_t kMaxCached = 32;
  Eigen::Matrix2d keyframe_inverse[kMaxCached];
  for (std::size_t k = 0; k < keyframes.size() && k < kMaxCached; ++k)
    keyframe_inverse[k] = Se2{0, 0, -keyframes[k].pose.yaw_rad}.rotation();
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d mu_w = R * source[i].mean + x.head<2>();
    const Eigen::Vector2d n_w = R * source[i].normal;
    for (std::size_t k = 0; k < keyframes.size(); ++k) {
      // The query in the keyframe's own frame, where its index lives.
      const Se2& pose = keyframes[k].pose;
      const Eigen::Matrix2d RkT =
          k < kMaxCached ? keyframe_inverse[k] : Se2{0, 0, -pose.yaw_rad}.rotation();
      const Eigen::Vector2d q = RkT * (mu_w - pose.translation());
      int j = -1;
      float d2 = 0;
      if (!keyframes[k].index->nearestWithin(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                             static_cast<float>(radius_m), j, d2))
        continue;
      const TargetFeature& t = (*targets[k])[j];
      const double alignment = n_w.dot(t.normal);
      if (alignment <= cos_gate) continue;
      const double w = params.similarity_weights
                           ? similarityWeight(source[i], (*keyframes[k].features)[j], alignment)
                           : 1.0;
      out.terms.push_back({source[i].mean, t.mean, t.normal, t.information, w});
      out.matches.push_back({static_cast<int>(i), static_cast<int>(k), j});
      out.normal_scatter += t.normal * t.normal.transpose();
    }
  }
}

}  // namespace cfear
