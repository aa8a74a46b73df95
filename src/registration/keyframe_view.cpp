#include "cfear/registration/keyframe_view.h"

#include <Eigen/LU>

namespace cfear {

void targetFeaturesInWorld(const KeyframeView& keyframe, const RegistrationParams& params,
                           std::vector<TargetFeature>& out) {
  out.clear();
  const Eigen::Matrix2d Rk = keyframe.pose.rotation();
  const Eigen::Vector2d tk = keyframe.pose.translation();
  for (const auto& f : *keyframe.features) {
    // The covariance of a keyframe surface point is in the keyframe's frame: rotate it into
    // the world before adding the regularization and inverting.
    const Eigen::Matrix2d Cw =
        params.regularization * Eigen::Matrix2d::Identity() + Rk * f.covariance * Rk.transpose();
    out.push_back({Rk * f.mean + tk, Rk * f.normal,
                   params.cost == CostType::kP2D ? Eigen::Matrix2d(Cw.inverse())
                                                 : Eigen::Matrix2d::Identity()});
  }
}

}  // namespace cfear
