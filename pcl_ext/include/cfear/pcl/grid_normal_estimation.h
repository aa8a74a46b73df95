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

template <typename PointIn, typename PointOut = PointSurface>
class GridNormalEstimation : public pcl::PCLBase<PointIn> {
 public:
  using PointCloudIn = pcl::PointCloud<PointIn>;
  using PointCloudOut = pcl::PointCloud<PointOut>;

  GridNormalEstimation() = default;

  // Grid cell size r, also the gathering radius (metres).
  void setResolution(double r) { params_.grid_resolution_m = r; }
  double getResolution() const { return params_.grid_resolution_m; }
  void setMinPointsPerCell(int n) { params_.min_points_per_cell = n; }
  // Weights max(I - offset, 0) when on (needs an intensity field), 1 otherwise.
  void setIntensityWeighting(bool on) { params_.intensity_weighting = on; }
  void setParams(const SurfaceFeatureParams& params) { params_ = params; }
  const SurfaceFeatureParams& getParams() const { return params_; }
  // Where the sensor was, in the cloud's frame: normals are flipped to face it.
  void setSensorOrigin(double x, double y) { sensor_ = {x, y}; }

  // One surface point per valid cell. An empty or all-NaN input gives an empty output.
  void compute(PointCloudOut& output);
  // The same as the core's features.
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
