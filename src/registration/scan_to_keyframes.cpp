#include "cfear/registration/scan_to_keyframes.h"

#include <cmath>

#include "cfear/angles.h"
#include "cfear/registration/convergence.h"
#include "cfear/registration/covariance.h"
#include "cfear/registration/degeneracy.h"
#include "cfear/registration/levenberg_marquardt.h"
#include "cfear/registration/registration_scratch.h"
#include "cfear/registration/schedule.h"

namespace cfear {

RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes, const Se2& guess,
                                       const RegistrationParams& params,
                                       const IterationCallback& callback) {
  RegistrationScratch scratch;
  return registerToKeyframes(source, keyframes, guess, params, scratch, callback);
}

RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes, const Se2& guess,
                                       const RegistrationParams& params,
                                       RegistrationScratch& scratch,
                                       const IterationCallback& callback) {
  RegistrationResult result;
  result.pose = guess;
  if (!guess.allFinite() || keyframes.empty()) {
    result.reason = StopReason::kInvalidInput;
    return result;
  }
  std::vector<const std::vector<TargetFeature>*>& targets = scratch.targets;
  targets.assign(keyframes.size(), nullptr);
  if (scratch.computed.size() < keyframes.size()) scratch.computed.resize(keyframes.size());
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    if (keyframes[k].targets) {
      targets[k] = keyframes[k].targets;
    } else {
      targetFeaturesInWorld(keyframes[k], params, scratch.computed[k]);
      targets[k] = &scratch.computed[k];
    }
  }

  Eigen::Vector3d x(guess.x_m, guess.y_m, guess.yaw_rad);
  Association& association = scratch.association;
  NormalSpread spread;
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  OuterConvergence convergence(params);
  scratch.memory.forget();  // a new source or new keyframes: nothing carries over
  result.reason = StopReason::kIterationLimit;
  for (int outer = 0; outer < params.max_outer_iterations; ++outer) {
    const OuterStage stage = outerStage(outer, params);
    associate(source, keyframes, targets, x, stage.radius_m, params, association, &scratch.memory);
    result.correspondences = static_cast<int>(association.terms.size());
    if (result.correspondences < params.min_correspondences) {
      result.reason = StopReason::kTooFewCorrespondences;
      result.pose = guess;
      result.converged = false;
      return result;
    }
    spread = normalSpread(association.normal_scatter);
    result.normal_spread = spread.ratio;

    const Eigen::Vector3d x_start = x;
    const LmOutcome lm =
        levenbergMarquardt(association.terms, params.cost, {stage.loss, params.loss_scale},
                           params.max_inner_iterations, params.relative_cost_epsilon, x);
    result.inner_iterations += lm.iterations;
    hessian = lm.hessian;
    result.outer_iterations = outer + 1;
    result.cost = lm.cost;
    if (callback) callback({x(0), x(1), x(2)}, association.matches);

    const double mean_cost = lm.cost / association.terms.size();
    const auto verdict = convergence.after(outer, stage, mean_cost, x_start, x);
    if (verdict == OuterConvergence::Verdict::kRevert) x = x_start;
    if (verdict != OuterConvergence::Verdict::kContinue) {
      result.reason = StopReason::kConverged;
      break;
    }
  }

  result.pose = {x(0), x(1), std::remainder(x(2), kTwoPi)};
  result.covariance = poseCovariance(hessian, result.cost, result.correspondences);
  result.weak_direction = spread.weak_direction;
  if (result.normal_spread < params.min_normal_spread) {
    result.constrained_pose = constrainedPose(result.pose, guess, spread.weak_direction);
    result.reason = StopReason::kDegenerate;
    result.converged = false;
    result.pose = guess;
    return result;
  }
  result.converged = true;
  return result;
}

}  // namespace cfear
