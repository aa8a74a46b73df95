#include "cfear/pcl/radar_cloud.h"

#include "cfear/features/motion_compensation.h"

namespace cfear {

void toPointCloud(const RadarPoints& points, pcl::PointCloud<PointRadar>& cloud) {
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    PointRadar& p = cloud[i];
    p.x = points[i].x_m;
    p.y = points[i].y_m;
    p.z = 0.0f;
    p.data[3] = 1.0f;
    p.intensity = points[i].intensity;
    p.time_offset_s = points[i].time_offset_s;
  }
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.height = 1;
  cloud.is_dense = true;
}

RadarPoints toRadarPoints(const pcl::PointCloud<PointRadar>& cloud) {
  RadarPoints points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) points.push_back({p.x, p.y, p.intensity, p.time_offset_s});
  return points;
}

void compensateMotion(pcl::PointCloud<PointRadar>& cloud, const Se2& motion_per_sweep,
                      double sweep_s) {
  RadarPoints points = toRadarPoints(cloud);
  compensateMotion(points, motion_per_sweep, sweep_s);
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud[i].x = points[i].x_m;
    cloud[i].y = points[i].y_m;
  }
}

}  // namespace cfear
