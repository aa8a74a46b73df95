#pragma once
// The statistics of one oriented surface point (docs/method.md, step 3), independent of
// PCL: intensity-weighted mean and covariance of the points gathered for a grid cell, the
// normal (eigenvector of the smallest eigenvalue, flipped towards the sensor), the validity
// tests and the planarity.
#include <Eigen/Core>
#include <vector>

namespace cfear {

struct SurfaceFeatureParams {
  double grid_resolution_m = 3.0;   // grid cell size r, also the gathering radius
  int min_points_per_cell = 6;      // a feature needs at least this many points
  bool intensity_weighting = true;  // w = max(I - intensity_offset, 0), else w = 1
  double intensity_offset = 60.0;   // the constant 60 of the authors' release (not z_min)
  double max_condition = 1e4;       // lambda_max / lambda_min must not exceed this
  double min_eigen_product = 1e-5;  // lambda_min * lambda_max must exceed this
};

struct SurfaceFeature {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int num_points = 0;
  double planarity = 0;       // log(1 + condition / 2)
  double mean_intensity = 0;  // of the gathered points
};

// Accumulates gathered points, then evaluates the feature. Reused across cells to avoid
// allocation in the per-scan loop.
class SurfaceFeatureAccumulator {
 public:
  void clear() { points_.clear(); }
  void add(double x, double y, double intensity) { points_.push_back({x, y, intensity}); }
  std::size_t size() const { return points_.size(); }
  // False if the cell does not make a valid feature (too few points, zero weight, a
  // degenerate or ill-conditioned covariance). `sensor` is where normals must face.
  bool evaluate(const SurfaceFeatureParams& params, const Eigen::Vector2d& sensor,
                SurfaceFeature& out) const;

 private:
  struct P {
    double x, y, intensity;
  };
  std::vector<P> points_;
};

}  // namespace cfear
