// The shortest way to use RadarKStrongestFilter from PCL: load a dense polar cloud saved by
// `cfear_convert --dense` (or build one with cfear::polarScanToCloud), filter it like any
// pcl::FilterIndices, save the result.
//   example_k_strongest_filter dense_scan.pcd filtered.pcd
#include <pcl/io/pcd_io.h>

#include <cstdio>

#include "cfear/pcl/point_types.h"
#include "cfear/pcl/radar_k_strongest.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <dense polar scan.pcd> <output.pcd>\n", argv[0]);
    return 2;
  }
  pcl::PointCloud<cfear::PointRadar>::Ptr polar(new pcl::PointCloud<cfear::PointRadar>);
  if (pcl::io::loadPCDFile(argv[1], *polar) != 0) {
    std::fprintf(stderr, "%s: cannot read PCD file\n", argv[1]);
    return 1;
  }
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  filter.setInputCloud(polar);
  filter.setK(12);             // bins per azimuth
  filter.setMinIntensity(60);  // z_min
  filter.setMinDistance(2.5);  // metres
  pcl::PointCloud<cfear::PointRadar> filtered;
  filter.filter(filtered);
  std::printf("%zu of %zu bins kept\n", filtered.size(), polar->size());
  return pcl::io::savePCDFileBinary(argv[2], filtered) == 0 ? 0 : 1;
}
