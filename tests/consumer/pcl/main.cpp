// Filters a hand-made organized polar cloud through the installed cfear::pcl.
#include <cfear/pcl/point_types.h>
#include <cfear/pcl/radar_k_strongest.h>

#include <cstdio>

int main() {
  pcl::PointCloud<cfear::PointRadar>::Ptr cloud(new pcl::PointCloud<cfear::PointRadar>(10, 2));
  for (std::uint32_t r = 0; r < 2; ++r)
    for (std::uint32_t c = 0; c < 10; ++c) {
      auto& p = cloud->at(c, r);
      p.x = 3.0f + c;
      p.y = 0.0f;
      p.z = 0.0f;
      p.intensity = 50.0f + 10.0f * c;
      p.time_offset_s = 0.0f;
    }
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setInputCloud(cloud);
  filter.setK(3);
  filter.setMinIntensity(60);
  pcl::Indices kept;
  filter.filter(kept);
  std::printf("kept %zu points\n", kept.size());
  return kept.size() == 6 ? 0 : 1;  // 3 strongest of each of the 2 azimuths
}
