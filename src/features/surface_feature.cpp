#include "cfear/features/surface_feature.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace cfear {

bool SurfaceFeatureAccumulator::evaluate(const SurfaceFeatureParams& params,
                                         const Eigen::Vector2d& sensor, SurfaceFeature& out) const {
  if (static_cast<int>(points_.size()) < params.min_points_per_cell) return false;
  double weight_sum = 0, intensity_sum = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points_) {
    const double w =
        params.intensity_weighting ? std::max(p.intensity - params.intensity_offset, 0.0) : 1.0;
    weight_sum += w;
    mean += w * Eigen::Vector2d(p.x, p.y);
    intensity_sum += p.intensity;
  }
  if (!(weight_sum > 0)) return false;  // every point exactly at the offset: no weight at all
  mean /= weight_sum;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points_) {
    const double w =
        params.intensity_weighting ? std::max(p.intensity - params.intensity_offset, 0.0) : 1.0;
    const Eigen::Vector2d d(p.x - mean.x(), p.y - mean.y());
    cov += (w / weight_sum) * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double l_min = eig.eigenvalues()(0), l_max = eig.eigenvalues()(1);
  // The release's tests: both eigenvalues positive, a bounded condition number, and a
  // product above a floor (rules out cells whose points are (nearly) one location).
  if (!(l_min > 0) || !(l_max > 0) || l_max / l_min > params.max_condition ||
      l_min * l_max <= params.min_eigen_product)
    return false;
  Eigen::Vector2d normal = eig.eigenvectors().col(0);
  if (normal.dot(sensor - mean) < 0) normal = -normal;
  out.mean = mean;
  out.normal = normal;
  out.covariance = cov;
  out.num_points = static_cast<int>(points_.size());
  out.planarity = std::log(1.0 + 0.5 * l_max / l_min);
  out.mean_intensity = intensity_sum / points_.size();
  return true;
}

}  // namespace cfear
