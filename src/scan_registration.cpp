#include "cfear/scan_registration.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "cfear/error.h"

namespace cfear {

std::string costTypeName(CostType c) {
  switch (c) {
    case CostType::kP2P:
      return "p2p";
    case CostType::kP2L:
      return "p2l";
    case CostType::kP2D:
      return "p2d";
  }
  return "p2d";
}

std::string lossTypeName(LossType l) {
  switch (l) {
    case LossType::kNone:
      return "none";
    case LossType::kHuber:
      return "huber";
    case LossType::kCauchy:
      return "cauchy";
  }
  return "none";
}

std::string stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kNotRun:
      return "not run";
    case StopReason::kConverged:
      return "converged";
    case StopReason::kIterationLimit:
      return "iteration limit";
    case StopReason::kTooFewCorrespondences:
      return "too few correspondences";
    case StopReason::kDegenerate:
      return "degenerate geometry";
    case StopReason::kInvalidInput:
      return "invalid input";
  }
  return "not run";
}

CostType costTypeFromName(const std::string& name) {
  if (name == "p2p") return CostType::kP2P;
  if (name == "p2l") return CostType::kP2L;
  if (name == "p2d") return CostType::kP2D;
  throw Error("", "unknown cost '" + name + "' (expected p2p, p2l or p2d)");
}

LossType lossTypeFromName(const std::string& name) {
  if (name == "none") return LossType::kNone;
  if (name == "huber") return LossType::kHuber;
  if (name == "cauchy") return LossType::kCauchy;
  throw Error("", "unknown loss '" + name + "' (expected none, huber or cauchy)");
}

namespace {

Eigen::Matrix2d rotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

double similarity(double a, double b) { return a + b > 0 ? 2.0 * std::min(a, b) / (a + b) : 0.0; }

// A correspondence with everything the inner loop needs, precomputed in the world frame.
struct Term {
  Eigen::Vector2d source_mean;    // mu_s in the scan frame
  Eigen::Vector2d target_mean;    // mu_t in the world
  Eigen::Vector2d target_normal;  // n_t in the world (P2L)
  Eigen::Matrix2d information;    // P2D: (lambda I + C_t^w)^-1; P2P: I
  double weight;
};

struct Loss {
  LossType type;
  double scale;
  double rho(double s) const {
    const double a2 = scale * scale;
    switch (type) {
      case LossType::kHuber:
        return s <= a2 ? s : 2.0 * scale * std::sqrt(s) - a2;
      case LossType::kCauchy:
        return a2 * std::log1p(s / a2);
      case LossType::kNone:
        break;
    }
    return s;
  }
  // d rho / d s: the iteratively reweighted least-squares weight.
  double drho(double s) const {
    const double a2 = scale * scale;
    switch (type) {
      case LossType::kHuber:
        return s <= a2 ? 1.0 : scale / std::sqrt(s);
      case LossType::kCauchy:
        return 1.0 / (1.0 + s / a2);
      case LossType::kNone:
        break;
    }
    return 1.0;
  }
};

struct Problem {
  CostType cost;
  Loss loss;
  std::vector<Term> terms;

  // Cost 1/2 sum w rho(s) and, if asked, the Gauss-Newton normal equations.
  double evaluate(const Eigen::Vector3d& x, Eigen::Matrix3d* H, Eigen::Vector3d* g) const {
    const Eigen::Matrix2d R = rotation(x(2));
    const Eigen::Matrix2d dR =
        (Eigen::Matrix2d() << -R(1, 0), -R(0, 0), R(0, 0), -R(1, 0)).finished();  // dR/dyaw
    double total = 0;
    if (H) H->setZero();
    if (g) g->setZero();
    for (const Term& t : terms) {
      const Eigen::Vector2d d = R * t.source_mean + x.head<2>() - t.target_mean;
      Eigen::Matrix<double, 2, 3> J;
      J.leftCols<2>().setIdentity();
      J.col(2) = dR * t.source_mean;
      if (cost == CostType::kP2L) {
        const double r = t.target_normal.dot(d);
        const double s = r * r;
        total += 0.5 * t.weight * loss.rho(s);
        if (H) {
          const Eigen::RowVector3d j = t.target_normal.transpose() * J;
          const double w = t.weight * loss.drho(s);
          *H += w * j.transpose() * j;
          *g += w * j.transpose() * r;
        }
      } else {
        const Eigen::Vector2d Od = t.information * d;
        const double s = d.dot(Od);
        total += 0.5 * t.weight * loss.rho(s);
        if (H) {
          const double w = t.weight * loss.drho(s);
          *H += w * J.transpose() * t.information * J;
          *g += w * J.transpose() * Od;
        }
      }
    }
    return total;
  }
};

}  // namespace

RegistrationResult registerToKeyframes(const std::vector<SurfaceFeature>& source,
                                       const std::vector<KeyframeView>& keyframes,
                                       const Planar& guess, const RegistrationParams& params,
                                       const IterationCallback& callback) {
  RegistrationResult result;
  result.pose = guess;
  if (!std::isfinite(guess.x_m) || !std::isfinite(guess.y_m) || !std::isfinite(guess.yaw_rad) ||
      keyframes.empty()) {
    result.reason = StopReason::kInvalidInput;
    return result;
  }
  // Keyframe features in the world frame, once per call.
  struct WorldFeature {
    Eigen::Vector2d mean, normal;
    Eigen::Matrix2d information;
  };
  std::vector<std::vector<WorldFeature>> world(keyframes.size());
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const Eigen::Matrix2d Rk = rotation(keyframes[k].pose.yaw_rad);
    const Eigen::Vector2d tk(keyframes[k].pose.x_m, keyframes[k].pose.y_m);
    for (const auto& f : *keyframes[k].features) {
      const Eigen::Matrix2d Cw =
          params.regularization * Eigen::Matrix2d::Identity() + Rk * f.covariance * Rk.transpose();
      world[k].push_back({Rk * f.mean + tk, Rk * f.normal,
                          params.cost == CostType::kP2D ? Eigen::Matrix2d(Cw.inverse())
                                                        : Eigen::Matrix2d::Identity()});
    }
  }
  const double cos_gate = std::cos(params.normal_gate_deg * M_PI / 180.0);
  const int min_outer = params.coarse_to_fine ? std::max(3, params.min_outer) : params.min_outer;

  Eigen::Vector3d x(guess.x_m, guess.y_m, guess.yaw_rad);
  Problem problem{params.cost, {params.loss, params.loss_scale}, {}};
  std::vector<Correspondence> matches;
  Eigen::Vector2d weak_direction = Eigen::Vector2d::UnitX();
  Eigen::Matrix3d H_final = Eigen::Matrix3d::Zero();
  double previous_cost = -1;
  LossType previous_loss = params.loss;
  double previous_radius = -1;
  result.reason = StopReason::kIterationLimit;
  for (int outer = 0; outer < params.max_outer; ++outer) {
    // The schedule. Coarse-to-fine: convex Huber while far from the solution, then Cauchy
    // (stronger outlier rejection) with a tighter association radius.
    const bool fine = params.coarse_to_fine && outer >= 2;
    problem.loss.type =
        params.coarse_to_fine ? (fine ? LossType::kCauchy : LossType::kHuber) : params.loss;
    const double radius =
        outer == 0 ? params.first_radius_m : (fine ? params.fine_radius_m : params.radius_m);

    // Association: each source feature to its nearest feature in each keyframe.
    const Eigen::Matrix2d R = rotation(x(2));
    problem.terms.clear();
    matches.clear();
    Eigen::Matrix2d normal_scatter = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Eigen::Vector2d mu_w = R * source[i].mean + x.head<2>();
      const Eigen::Vector2d n_w = R * source[i].normal;
      for (std::size_t k = 0; k < keyframes.size(); ++k) {
        const Eigen::Matrix2d RkT = rotation(-keyframes[k].pose.yaw_rad);
        const Eigen::Vector2d q =
            RkT * (mu_w - Eigen::Vector2d(keyframes[k].pose.x_m, keyframes[k].pose.y_m));
        int j = -1;
        float d2 = 0;
        if (!keyframes[k].index->nearestWithin(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                               static_cast<float>(radius), j, d2))
          continue;
        const WorldFeature& t = world[k][j];
        const double alignment = n_w.dot(t.normal);
        if (alignment <= cos_gate) continue;
        const SurfaceFeature& tf = (*keyframes[k].features)[j];
        const double w = params.similarity_weights
                             ? similarity(source[i].num_points, tf.num_points) +
                                   std::max(alignment, 0.0) +
                                   similarity(source[i].planarity, tf.planarity)
                             : 1.0;
        problem.terms.push_back({source[i].mean, t.mean, t.normal, t.information, w});
        matches.push_back({static_cast<int>(i), static_cast<int>(k), j});
        normal_scatter += t.normal * t.normal.transpose();
      }
    }
    result.correspondences = static_cast<int>(problem.terms.size());
    if (result.correspondences < params.min_correspondences) {
      result.reason = StopReason::kTooFewCorrespondences;
      result.pose = guess;
      result.converged = false;
      return result;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> scatter(normal_scatter);
    const Eigen::Vector2d spread = scatter.eigenvalues();
    result.normal_spread = spread(1) > 0 ? spread(0) / spread(1) : 0.0;
    weak_direction = scatter.eigenvectors().col(0);

    // Levenberg-Marquardt on (t_x, t_y, yaw).
    const Eigen::Vector3d x_start = x;
    Eigen::Matrix3d H;
    Eigen::Vector3d g;
    double cost = problem.evaluate(x, &H, &g);
    double lambda = 1e-4;
    for (int inner = 0; inner < params.max_inner; ++inner) {
      ++result.inner_iterations;
      Eigen::Matrix3d A = H;
      A.diagonal() += lambda * (H.diagonal().array() + 1e-9).matrix();
      const Eigen::Vector3d step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Eigen::Vector3d candidate = x + step;
      const double candidate_cost = problem.evaluate(candidate, nullptr, nullptr);
      if (candidate_cost < cost) {
        const double decrease = (cost - candidate_cost) / std::max(cost, 1e-300);
        x = candidate;
        cost = problem.evaluate(x, &H, &g);
        lambda = std::max(lambda / 3.0, 1e-9);
        if (decrease < params.relative_cost_epsilon || step.norm() < 1e-10) break;
      } else {
        lambda *= 4.0;
        if (lambda > 1e8) break;
      }
    }
    H_final = H;
    result.outer_iterations = outer + 1;
    result.cost = cost;
    // Across re-associations the number of terms changes: compare the mean cost per term.
    const double mean_cost = cost / problem.terms.size();
    if (callback) callback({x(0), x(1), x(2)}, matches);

    // Outer convergence, judged only between iterations with the same loss and radius.
    const bool same_schedule = problem.loss.type == previous_loss && radius == previous_radius;
    const double moved = (x.head<2>() - x_start.head<2>()).norm();
    const double turned = std::abs(x(2) - x_start(2));
    if (outer + 1 >= min_outer && same_schedule) {
      if (mean_cost > previous_cost * (1.0 + 1e-9)) {  // worse than before re-association: revert
        x = x_start;
        result.reason = StopReason::kConverged;
        break;
      }
      const double relative = std::abs(previous_cost - mean_cost) / std::max(previous_cost, 1e-300);
      if (relative < params.relative_cost_epsilon ||
          (moved < params.translation_epsilon_m && turned < params.rotation_epsilon_rad)) {
        result.reason = StopReason::kConverged;
        break;
      }
    }
    previous_cost = mean_cost;
    previous_loss = problem.loss.type;
    previous_radius = radius;
  }

  result.pose = {x(0), x(1), std::remainder(x(2), 2 * M_PI)};
  // Covariance of the estimate: the inverse Gauss-Newton Hessian scaled by the residual
  // variance per degree of freedom.
  const double dof = std::max(1, result.correspondences - 3);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(H_final);
  result.covariance = lu.isInvertible() ? Eigen::Matrix3d(lu.inverse() * (2.0 * result.cost / dof))
                                        : Eigen::Matrix3d::Constant(INFINITY);
  if (result.normal_spread < params.min_normal_spread) {
    const Eigen::Vector2d t_est(x(0), x(1)), t_guess(guess.x_m, guess.y_m);
    const Eigen::Vector2d t = t_est + weak_direction * weak_direction.dot(t_guess - t_est);
    result.constrained_pose = {t.x(), t.y(), result.pose.yaw_rad};
    result.reason = StopReason::kDegenerate;
    result.converged = false;
    result.pose = guess;
    return result;
  }
  result.converged = true;
  return result;
}

}  // namespace cfear
