#pragma once
// The core's radar points (cfear/features/radar_point.h) as a pcl::PointCloud<PointRadar> and
// back, and motion compensation (docs/method.md, step 2) for such clouds: thin adapters over
// the core, so a PCL user and the odometry run the same code.
#include <pcl/point_cloud.h>

#include "cfear/features/radar_point.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pose.h"

namespace cfear {

// An unorganized cloud (height 1), z = 0.
void toPointCloud(const RadarPoints& points, pcl::PointCloud<PointRadar>& cloud);
RadarPoints toRadarPoints(const pcl::PointCloud<PointRadar>& cloud);

// cfear::compensateMotion on the cloud's points: p' = R(s yaw_m) p + s t_m, s = time offset /
// sweep; z is left as it is.
void compensateMotion(pcl::PointCloud<PointRadar>& cloud, const Se2& motion_per_sweep,
                      double sweep_s);

}  // namespace cfear
