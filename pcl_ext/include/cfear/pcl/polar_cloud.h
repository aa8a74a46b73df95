#pragma once
// A whole PolarScan as an organized PCL cloud: height = azimuths, width = range bins, one
// point per bin at its Cartesian position (z = 0) with its intensity and azimuth time. This
// is the input RadarKStrongestFilter takes through the PCL interface, and what
// `cfear_convert --dense` saves.
#include <pcl/point_cloud.h>

#include "cfear/pcl/point_types.h"
#include "cfear/polar_scan.h"

namespace cfear {

void polarScanToCloud(const PolarScan& scan, pcl::PointCloud<PointRadar>& cloud);

}  // namespace cfear
