// Explicit instantiations of GridNormalEstimation for the project's radar points and PCL's
// common types, and the PointSurface conversions.
#include "cfear/pcl/impl/grid_normal_estimation.hpp"

#include <pcl/impl/pcl_base.hpp>

#include "cfear/pcl/point_types.h"

namespace cfear {

void toPointSurface(const SurfaceFeature& f, PointSurface& p) {
  p.x = static_cast<float>(f.mean.x());
  p.y = static_cast<float>(f.mean.y());
  p.z = 0.0f;
  p.data[3] = 1.0f;
  p.normal_x = static_cast<float>(f.normal.x());
  p.normal_y = static_cast<float>(f.normal.y());
  p.normal_z = 0.0f;
  p.data_n[3] = 0.0f;
  p.cov[0] = static_cast<float>(f.covariance(0, 0));
  p.cov[1] = static_cast<float>(f.covariance(0, 1));
  p.cov[2] = static_cast<float>(f.covariance(1, 0));
  p.cov[3] = static_cast<float>(f.covariance(1, 1));
  p.num_points = static_cast<float>(f.num_points);
  p.planarity = static_cast<float>(f.planarity);
  p.intensity = static_cast<float>(f.mean_intensity);
  p.pad_ = 0.0f;
}

SurfaceFeature fromPointSurface(const PointSurface& p) {
  SurfaceFeature f;
  f.mean = {p.x, p.y};
  f.normal = Eigen::Vector2d(p.normal_x, p.normal_y).normalized();
  f.covariance << p.cov[0], p.cov[1], p.cov[2], p.cov[3];
  f.num_points = static_cast<int>(p.num_points);
  f.planarity = p.planarity;
  f.mean_intensity = p.intensity;
  return f;
}

}  // namespace cfear

template class pcl::PCLBase<cfear::PointSurface>;
template class cfear::GridNormalEstimation<cfear::PointRadar, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZI, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZ, cfear::PointSurface>;
template class cfear::GridNormalEstimation<cfear::PointSurface, cfear::PointSurface>;
