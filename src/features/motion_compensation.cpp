#include "cfear/features/motion_compensation.h"

#include <cmath>

namespace cfear {

void compensateMotion(RadarPoints& points, const Se2& motion, double sweep_s) {
  if (!(sweep_s > 0)) return;
  // The points of one azimuth share its time offset and come in a run: one sin/cos per
  // azimuth, not per point.
  float last_offset_s = 0;
  double s = 0, c = 1, sn = 0;
  bool have = false;
  for (auto& p : points) {
    if (!have || p.time_offset_s != last_offset_s) {
      s = p.time_offset_s / sweep_s;
      const double yaw = s * motion.yaw_rad;
      c = std::cos(yaw);
      sn = std::sin(yaw);
      last_offset_s = p.time_offset_s;
      have = true;
    }
    const double x = c * p.x_m - sn * p.y_m + s * motion.x_m;
    const double y = sn * p.x_m + c * p.y_m + s * motion.y_m;
    p.x_m = static_cast<float>(x);
    p.y_m = static_cast<float>(y);
  }
}

}  // namespace cfear
