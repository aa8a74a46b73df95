#pragma once
// GridNormalEstimation: CFEAR's oriented surface points (docs/method.md, step 3) as a PCL
// class, a thin adapter over cfear::GridFeatureExtractor (the odometry's own code). Like
// pcl::VoxelGridCovariance it outputs one point per grid cell, so it follows the PCLBase
// input/indices conventions with its own compute(output) rather than pcl::Feature.
//
// The authors' behaviour is the default: voxel-grid centroids with leaf r, then for each
// centroid all input points within radius r (cells overlap), at least 6 points, intensity
// weights w = max(I - 60, 0), the eigenvalue tests, normals towards the sensor. Points with a
// non-finite coordinate are ignored; point types without an intensity field get unit weights.
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include "cfear/features/grid_features.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/surface_cloud.h"

namespace cfear {

/// CFEAR's oriented surface points (docs/method.md, step 3) for a PCL cloud: one output point
/// per valid grid cell (mean, normal facing the sensor, covariance, planarity), the same as
/// the odometry's GridFeatureExtractor makes. Give the input as for any pcl::PCLBase
/// (setInputCloud, optionally setIndices), then call compute(). The settings are checked at
/// compute(), which throws cfear::Error for one outside SurfaceFeatureParams' ranges.
/// \tparam PointIn any point type with x, y and z; with an intensity field the points are
/// weighted by it. The library is compiled for PointRadar, PointSurface, pcl::PointXYZ,
/// PointXYZI, PointXYZINormal, PointNormal and PointXYZRGB; others need PCL_NO_PRECOMPILE
/// \tparam PointOut the output point type, PointSurface
template <typename PointIn, typename PointOut = PointSurface>
class GridNormalEstimation : public pcl::PCLBase<PointIn> {
 public:
  using PointCloudIn = pcl::PointCloud<PointIn>;    ///< the input cloud
  using PointCloudOut = pcl::PointCloud<PointOut>;  ///< the surface points

  /// With SurfaceFeatureParams' defaults (r = 3 m, 6 points per cell, intensity weights) and
  /// the sensor at the origin.
  GridNormalEstimation() = default;

  /// Grid cell size r, also the gathering radius (metres; default 3, [0.05, 100]).
  void setResolution(double r) { params_.grid_resolution_m = r; }
  /// Grid cell size r, metres.
  double getResolution() const { return params_.grid_resolution_m; }
  /// A cell makes a surface point only with at least n gathered points (default 6, [2, 1e5]).
  void setMinPointsPerCell(int n) { params_.min_points_per_cell = n; }
  /// Weights max(I - offset, 0) when on (needs an intensity field), 1 otherwise.
  void setIntensityWeighting(bool on) { params_.intensity_weighting = on; }
  /// All settings at once (the odometry's OdometryConfig::features).
  void setParams(const SurfaceFeatureParams& params) { params_ = params; }
  /// All settings.
  const SurfaceFeatureParams& getParams() const { return params_; }
  /// Where the sensor was, in the cloud's frame: normals are flipped to face it.
  void setSensorOrigin(double x, double y) { sensor_ = {x, y}; }

  /// One surface point per valid cell. An empty or all-NaN input gives an empty output.
  void compute(PointCloudOut& output);
  /// The same as the core's features.
  void compute(std::vector<SurfaceFeature>& features);

 protected:
  using pcl::PCLBase<PointIn>::input_;
  using pcl::PCLBase<PointIn>::indices_;
  using pcl::PCLBase<PointIn>::initCompute;
  using pcl::PCLBase<PointIn>::deinitCompute;

 private:
  SurfaceFeatureParams params_;
  Eigen::Vector2d sensor_ = Eigen::Vector2d::Zero();
  GridFeatureExtractor extractor_;
  RadarPoints points_;
  std::vector<SurfaceFeature> features_;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/grid_normal_estimation.hpp"
#endif
