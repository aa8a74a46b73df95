#pragma once
// Moving a cloud of surface points: positions, normals and covariances all rotate
// (pcl::transformPointCloud would move the positions only).
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include "cfear/pcl/point_types.h"

namespace cfear {

void transformSurfaceCloud(const pcl::PointCloud<PointSurface>& in,
                           pcl::PointCloud<PointSurface>& out, const Eigen::Matrix4f& transform);

}  // namespace cfear
