#pragma once
// The core's surface points (cfear/features/surface_feature.h) as cfear::PointSurface and
// back, whole clouds of them, and moving such a cloud (positions, normals
// and covariances all rotate; pcl::transformPointCloud would move the positions only).
#include <pcl/point_cloud.h>

#include <Eigen/Core>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pcl/point_types.h"

namespace cfear {

void toPointSurface(const SurfaceFeature& f, PointSurface& p);
// The covariance as stored, the normal normalised.
SurfaceFeature fromPointSurface(const PointSurface& p);
void toPointCloud(const std::vector<SurfaceFeature>& features,
                  pcl::PointCloud<PointSurface>& cloud);
std::vector<SurfaceFeature> toSurfaceFeatures(const pcl::PointCloud<PointSurface>& cloud);

void transformSurfaceCloud(const pcl::PointCloud<PointSurface>& in,
                           pcl::PointCloud<PointSurface>& out, const Eigen::Matrix4f& transform);

}  // namespace cfear
