#pragma once
// Motion compensation (cfear_method.md, step 2). A spinning radar takes a quarter second
// per sweep, so a moving sensor sees each azimuth from a different pose. With the motion
// over one sweep, T_m = (t_m, yaw_m), assumed constant, a point measured at a fraction
// s = time_offset / sweep of the sweep away from mid-sweep is moved to where it would have
// been seen from the mid-sweep pose: p' = R(s yaw_m) p + s t_m. The scan then refers to
// mid-sweep, the scan timestamp convention.
#include <pcl/point_cloud.h>

#include "cfear/pcl/point_types.h"
#include "cfear/pose.h"

namespace cfear {

// `motion_per_sweep` is the sensor's motion over one sweep duration `sweep_s` (seconds),
// expressed in the sensor frame (e.g. the previous scan-to-scan estimate).
void compensateMotion(pcl::PointCloud<PointRadar>& cloud, const Planar& motion_per_sweep,
                      double sweep_s);

}  // namespace cfear
