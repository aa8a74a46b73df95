#include "cfear/odometry/cfear_matcher.h"

#include <cmath>

namespace cfear {

namespace {

// TEMPORARY, for one commit: the float rounding that the odometry's former detour through
// PCL types applied (surface points stored as cfear::PointSurface, poses as Eigen::Matrix4f),
// kept here only to show that the restructure alone changes no trajectory bit.
// Through memory: GCC 12's SLP vectorizer drops a float round trip inside Eigen expressions.
double f32(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}
SurfaceFeature legacyRounded(const SurfaceFeature& f) {
  SurfaceFeature r;
  r.mean = Eigen::Vector2d(f32(f.mean.x()), f32(f.mean.y()));
  r.normal = Eigen::Vector2d(f32(f.normal.x()), f32(f.normal.y())).normalized();
  r.covariance << f32(f.covariance(0, 0)), f32(f.covariance(0, 1)), f32(f.covariance(1, 0)),
      f32(f.covariance(1, 1));
  r.num_points = static_cast<int>(f32(f.num_points));
  r.planarity = f32(f.planarity);
  r.mean_intensity = f32(f.mean_intensity);
  return r;
}
std::vector<SurfaceFeature> legacyRounded(const std::vector<SurfaceFeature>& features) {
  std::vector<SurfaceFeature> out;
  for (const auto& f : features) out.push_back(legacyRounded(f));
  return out;
}
// A float matrix as its entries are in memory (the former detour passed them between
// translation units, so they were).
Eigen::Matrix4f stored(const Eigen::Matrix4f& T) {
  Eigen::Matrix4f out;
  for (int i = 0; i < 16; ++i) {
    volatile float v = T.data()[i];
    out.data()[i] = v;
  }
  return out;
}
Eigen::Matrix4f toFloat(const Eigen::Matrix4d& T) {
  Eigen::Matrix4f out;
  for (int i = 0; i < 16; ++i) {
    volatile float v = static_cast<float>(T.data()[i]);
    out.data()[i] = v;
  }
  return out;
}
Se2 planarOf(const Eigen::Matrix4f& T) {
  const float x = T(0, 3), y = T(1, 3), s = T(1, 0), c = T(0, 0);
  volatile float yaw = std::atan2(s, c);
  return {x, y, yaw};
}
Se2 legacyRounded(const Se2& p) { return planarOf(toFloat(p.matrix())); }

}  // namespace

void CfearMatcher::addKeyframe(const MatcherScan& scan, const Se2& pose) {
  keyframes_.push_back(std::make_unique<Keyframe>(legacyRounded(scan.features),
                                                  legacyRounded(pose),
                                                  static_cast<float>(params_.first_radius_m)));
}

void CfearMatcher::removeOldestKeyframe() {
  if (!keyframes_.empty()) keyframes_.pop_front();
}

MatchResult CfearMatcher::match(const MatcherScan& scan, const Se2& guess) {
  MatchResult out;
  out.pose = guess;
  result_ = RegistrationResult();
  result_.pose = guess;
  views_.clear();
  std::size_t target_features = 0;
  for (const auto& kf : keyframes_) {
    target_features += kf->features().size();
    if (!kf->features().empty()) views_.push_back(kf->view());
  }
  if (scan.features.empty() || target_features == 0) {
    result_.reason = StopReason::kInvalidInput;
  } else {
    const Eigen::Matrix4f guess_f = toFloat(guess.matrix());
    result_ = registerToKeyframes(legacyRounded(scan.features), views_, planarOf(guess_f), params_);
    if (result_.converged) {
      const double dyaw = result_.pose.yaw_rad - planarOf(guess_f).yaw_rad;
      Eigen::Matrix4f T = guess_f;
      T.topLeftCorner<3, 3>() =
          Eigen::AngleAxisf(static_cast<float>(dyaw), Eigen::Vector3f::UnitZ()).toRotationMatrix() *
          guess_f.topLeftCorner<3, 3>();
      T(0, 3) = static_cast<float>(result_.pose.x_m);
      T(1, 3) = static_cast<float>(result_.pose.y_m);
      out.pose = Se2::fromMatrix(stored(T).cast<double>());
    }
  }
  out.converged = result_.converged;
  out.reason = result_.reason;
  if (result_.reason == StopReason::kDegenerate) out.constrained_pose = result_.constrained_pose;
  out.outer_iterations = result_.outer_iterations;
  out.inner_iterations = result_.inner_iterations;
  out.correspondences = result_.correspondences;
  return out;
}

std::unique_ptr<ScanMatcher> makeCfearMatcher(const RegistrationParams& params) {
  return std::make_unique<CfearMatcher>(params);
}

}  // namespace cfear
