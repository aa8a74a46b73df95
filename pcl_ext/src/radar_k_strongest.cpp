// Explicit instantiations of RadarKStrongestFilter for the project's point type and for
// pcl::PointXYZI. PCL's own template bodies are included here (and only here) so the custom
// point type links.
#include "cfear/pcl/impl/radar_k_strongest.hpp"

#include <pcl/filters/impl/filter.hpp>
#include <pcl/filters/impl/filter_indices.hpp>
#include <pcl/impl/pcl_base.hpp>

#include "cfear/pcl/point_types.h"

template class pcl::PCLBase<cfear::PointRadar>;
template class pcl::Filter<cfear::PointRadar>;
template class pcl::FilterIndices<cfear::PointRadar>;
template class cfear::RadarKStrongestFilter<cfear::PointRadar>;
template class cfear::RadarKStrongestFilter<pcl::PointXYZI>;
