#include "cfear/pcl/motion_compensation.h"

#include <cmath>

namespace cfear {

void compensateMotion(pcl::PointCloud<PointRadar>& cloud, const Planar& motion, double sweep_s) {
  if (!(sweep_s > 0)) return;
  for (auto& p : cloud) {
    const double s = p.time_offset_s / sweep_s;
    const double yaw = s * motion.yaw_rad, c = std::cos(yaw), sn = std::sin(yaw);
    const double x = c * p.x - sn * p.y + s * motion.x_m;
    const double y = sn * p.x + c * p.y + s * motion.y_m;
    p.x = static_cast<float>(x);
    p.y = static_cast<float>(y);
  }
}

}  // namespace cfear
