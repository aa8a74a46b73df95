// Explicit instantiations of HashGridSearch for the project's point types and for PCL's
// XYZ / XYZI. PCL's search.hpp is included here (and only here) so the base class's bodies
// are compiled for the custom point types, which libpcl_search does not instantiate.
#include "cfear/pcl/impl/hash_grid_search.hpp"

#include <pcl/search/impl/search.hpp>

#include "cfear/pcl/point_types.h"

template class cfear::HashGridSearch<cfear::PointSurface>;
template class cfear::HashGridSearch<cfear::PointRadar>;
template class cfear::HashGridSearch<pcl::PointXYZI>;
template class cfear::HashGridSearch<pcl::PointXYZ>;
