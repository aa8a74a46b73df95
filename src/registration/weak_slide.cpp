#include "cfear/registration/weak_slide.h"

namespace cfear {

SlideParams slideParamsOf(const RegistrationParams& params) {
  SlideParams slide;
  slide.min_prominence = params.slide_min_prominence;
  slide.min_gain_share = params.slide_min_gain;
  slide.window_m = params.slide_window_m;
  return slide;
}

bool isWeak(const RegistrationResult& result, const RegistrationParams& params) {
  return result.reason == StopReason::kDegenerate ||
         (result.converged && result.normal_spread < params.slide_max_spread);
}

SlideResult slideWeakRegistration(RegistrationResult& result, const RadarPoints& scan_points,
                                  const std::vector<SlideTarget>& targets,
                                  const SlideParams& params, SlideScratch& scratch) {
  const Se2 start =
      result.reason == StopReason::kDegenerate ? result.constrained_pose : result.pose;
  const SlideResult slide =
      slideAlong(scan_points, targets, start, result.weak_direction, params, scratch);
  if (slide.found) {
    const Eigen::Vector2d t = start.translation() + slide.shift_m * result.weak_direction;
    result.pose = {t.x(), t.y(), start.yaw_rad};
    result.converged = true;
  }
  return slide;
}

}  // namespace cfear
