#pragma once
// The statistics of one oriented surface point (docs/method.md, step 3), independent of
// PCL: intensity-weighted mean and covariance of the points gathered for a grid cell, the
// normal (eigenvector of the smallest eigenvalue, flipped towards the sensor), the validity
// tests and the planarity.
#include <Eigen/Core>
#include <vector>

namespace cfear {

/// How the grid surface points are made (docs/method.md, step 3); the ranges are those the
/// configuration files accept (odometry/config_text.h).
struct SurfaceFeatureParams {
  /// Grid cell size r, also the gathering radius, m; [0.05, 100].
  double grid_resolution_m = 3.0;
  int min_points_per_cell = 6;      ///< a feature needs at least this many points; [2, 1e5]
  bool intensity_weighting = true;  ///< w = max(I - intensity_offset, 0), else w = 1 (M3)
  /// The constant 60 of the authors' release (not z_min), raw intensity units; [0, 255].
  double intensity_offset = 60.0;
  double max_condition = 1e4;  ///< lambda_max / lambda_min must not exceed this; [1, 1e15]
  /// Lambda_min * lambda_max must exceed this, m^4 (rules out cells whose points are nearly
  /// one location); [0, 1e6].
  double min_eigen_product = 1e-5;
};

/// One oriented surface point: the statistics of the points gathered for a grid cell, in the
/// frame of those points (the scan's, or the world's for a keyframe map).
struct SurfaceFeature {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  ///< weighted mean mu of the points, m (M4)
  /// Unit normal: the eigenvector of the covariance's smaller eigenvalue, facing the sensor
  /// (M5).
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  /// Weighted covariance C of the points about the mean, weights summing to 1, m^2 (M4).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int num_points = 0;         ///< the points gathered
  double planarity = 0;       ///< log(1 + condition / 2)
  double mean_intensity = 0;  ///< of the gathered points (unweighted), raw intensity units
};

/// Accumulates gathered points, then evaluates the feature. Reused across cells to avoid
/// allocation in the per-scan loop.
class SurfaceFeatureAccumulator {
 public:
  /// Forgets the gathered points (keeps the buffer) for the next cell.
  void clear() { points_.clear(); }
  /// Gathers one point: its position (m) and raw intensity.
  void add(double x, double y, double intensity) { points_.push_back({x, y, intensity}); }
  /// The points gathered since the last clear().
  std::size_t size() const { return points_.size(); }
  /// False if the cell does not make a valid feature (too few points, zero weight, a
  /// degenerate or ill-conditioned covariance). `sensor` is where normals must face.
  bool evaluate(const SurfaceFeatureParams& params, const Eigen::Vector2d& sensor,
                SurfaceFeature& out) const;

 private:
  struct P {
    double x, y, intensity;
  };
  std::vector<P> points_;
};

}  // namespace cfear
