// Explicit instantiations of GridNormalEstimation for the project's radar points and PCL's
// common types.
#include "cfear/pcl/impl/grid_normal_estimation.hpp"

#include <pcl/impl/pcl_base.hpp>

#include "cfear/pcl/point_types.h"

template class pcl::PCLBase<cfear::PointSurface>;
template class cfear::GridNormalEstimation<cfear::PointRadar, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZI, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZ, cfear::PointSurface>;
template class cfear::GridNormalEstimation<cfear::PointSurface, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZINormal, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointNormal, cfear::PointSurface>;
template class cfear::GridNormalEstimation<pcl::PointXYZRGB, cfear::PointSurface>;
