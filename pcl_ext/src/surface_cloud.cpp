#include "cfear/pcl/surface_cloud.h"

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

void toPointCloud(const std::vector<SurfaceFeature>& features,
                  pcl::PointCloud<PointSurface>& cloud) {
  cloud.resize(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) toPointSurface(features[i], cloud[i]);
  cloud.width = static_cast<std::uint32_t>(features.size());
  cloud.height = 1;
  cloud.is_dense = true;
}

std::vector<SurfaceFeature> toSurfaceFeatures(const pcl::PointCloud<PointSurface>& cloud) {
  std::vector<SurfaceFeature> features;
  features.reserve(cloud.size());
  for (const auto& p : cloud) features.push_back(fromPointSurface(p));
  return features;
}

void transformSurfaceCloud(const pcl::PointCloud<PointSurface>& in,
                           pcl::PointCloud<PointSurface>& out, const Eigen::Matrix4f& T) {
  out = in;
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>();
  const Eigen::Matrix2f R2 = R.topLeftCorner<2, 2>();
  for (auto& p : out) {
    p.getVector3fMap() = R * p.getVector3fMap() + T.topRightCorner<3, 1>();
    p.getNormalVector3fMap() = R * p.getNormalVector3fMap();
    Eigen::Map<Eigen::Matrix<float, 2, 2, Eigen::RowMajor>> C(p.cov);
    const Eigen::Matrix2f rotated = R2 * C * R2.transpose();
    C = rotated;
  }
}

}  // namespace cfear
