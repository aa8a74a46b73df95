#include "cfear/pcl/surface_transform.h"

namespace cfear {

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
