#pragma once
// The real Oxford scans of oxford_fixture.h as PCL clouds: the k-strongest points as
// cfear::PointRadar, their surface points as cfear::PointSurface.
#include "cfear/pcl/radar_cloud.h"
#include "cfear/pcl/surface_cloud.h"
#include "oxford_fixture.h"

namespace cfear::test {

inline pcl::PointCloud<PointRadar>::Ptr pointCloud(const OxfordScans& scans, std::size_t i,
                                                   const Se2* motion = nullptr) {
  pcl::PointCloud<PointRadar>::Ptr cloud(new pcl::PointCloud<PointRadar>);
  toPointCloud(scans.data(i, motion).points, *cloud);
  return cloud;
}

inline pcl::PointCloud<PointSurface>::Ptr surfaceCloud(const OxfordScans& scans, std::size_t i,
                                                       const Se2* motion = nullptr) {
  pcl::PointCloud<PointSurface>::Ptr cloud(new pcl::PointCloud<PointSurface>);
  toPointCloud(scans.data(i, motion).features, *cloud);
  return cloud;
}

}  // namespace cfear::test
