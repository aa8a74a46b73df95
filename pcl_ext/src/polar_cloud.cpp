#include "cfear/pcl/polar_cloud.h"

#include <cmath>

namespace cfear {

void polarScanToCloud(const PolarScan& scan, pcl::PointCloud<PointRadar>& cloud) {
  cloud.resize(static_cast<std::size_t>(scan.num_azimuths) * scan.num_bins);
  cloud.width = static_cast<std::uint32_t>(scan.num_bins);
  cloud.height = static_cast<std::uint32_t>(scan.num_azimuths);
  cloud.is_dense = true;
  cloud.header.stamp = static_cast<std::uint64_t>(scan.timestamp_us);
  for (int a = 0; a < scan.num_azimuths; ++a) {
    const float c = static_cast<float>(std::cos(scan.azimuth_rad[a]));
    const float s = static_cast<float>(std::sin(scan.azimuth_rad[a]));
    const float dt = static_cast<float>(scan.azimuthTimeOffset_s(a));
    const std::uint8_t* row = scan.row(a);
    for (int b = 0; b < scan.num_bins; ++b) {
      PointRadar& p = cloud.at(b, a);
      const float range = static_cast<float>(scan.binRange_m(b));
      p.x = range * c;
      p.y = range * s;
      p.z = 0.0f;
      p.intensity = row[b];
      p.time_offset_s = dt;
    }
  }
}

}  // namespace cfear
