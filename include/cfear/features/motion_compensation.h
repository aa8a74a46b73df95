#pragma once
// Motion compensation (docs/method.md, step 2, eq. M2). A spinning radar takes a quarter
// second per sweep, so a moving sensor sees each azimuth from a different pose. With the
// motion over one sweep, T_m = (t_m, yaw_m), assumed constant, a point measured a fraction
// s = time_offset / sweep of the sweep away from mid-sweep is moved to where the mid-sweep
// pose would have seen it: p' = R(s yaw_m) p + s t_m. The scan then refers to mid-sweep,
// the scan timestamp convention.
#include "cfear/features/radar_point.h"
#include "cfear/pose.h"

namespace cfear {

// `motion_per_sweep` is the sensor's motion over one sweep of duration `sweep_s` (seconds),
// in the sensor frame (the odometry uses the previous scan-to-scan motion, scaled to one
// sweep). Nothing moves when sweep_s is not positive.
void compensateMotion(RadarPoints& points, const Se2& motion_per_sweep, double sweep_s);

}  // namespace cfear
