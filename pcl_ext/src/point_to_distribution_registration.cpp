// Explicit instantiations of PointToDistributionRegistration. PCL's registration, search and
// k-d tree template bodies are included in this one translation unit (it takes a while to
// compile), so the project's point types link.
#include "cfear/pcl/impl/point_to_distribution_registration.hpp"

#include <pcl/impl/pcl_base.hpp>
#include <pcl/kdtree/impl/kdtree_flann.hpp>
#include <pcl/search/impl/kdtree.hpp>
#include <pcl/search/impl/search.hpp>

#include "cfear/pcl/point_types.h"

template class pcl::search::KdTree<cfear::PointSurface>;
template class pcl::KdTreeFLANN<cfear::PointSurface>;
template class pcl::search::KdTree<cfear::PointRadar>;
template class pcl::KdTreeFLANN<cfear::PointRadar>;
template class cfear::PointToDistributionRegistration<cfear::PointSurface, cfear::PointSurface>;
template class cfear::PointToDistributionRegistration<cfear::PointRadar, cfear::PointRadar>;
template class cfear::PointToDistributionRegistration<pcl::PointXYZI, pcl::PointXYZI>;
template class cfear::PointToDistributionRegistration<pcl::PointXYZ, pcl::PointXYZ>;
// PCL's other common types with x, y, z (docs/pcl.md); any other type takes the header-only
// path (PCL_NO_PRECOMPILE).
template class cfear::PointToDistributionRegistration<pcl::PointXYZINormal, pcl::PointXYZINormal>;
template class cfear::PointToDistributionRegistration<pcl::PointNormal, pcl::PointNormal>;
template class cfear::PointToDistributionRegistration<pcl::PointXYZRGB, pcl::PointXYZRGB>;
