// PointToDistributionRegistration in the three ways a PCL user meets it:
//   1. plain clouds, exactly where pcl::IterativeClosestPoint was (features computed inside);
//   2. precomputed surface points (GridNormalEstimation), reused across registrations;
//   3. several keyframes at fixed poses: CFEAR's scan-to-multi-keyframe registration.
// Usage: example_registration <scan_a.pcd> <scan_b.pcd>   (PCDs written by cfear_convert)
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <sstream>

#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/point_to_distribution_registration.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <scan_a.pcd> <scan_b.pcd>\n", argv[0]);
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZI>::Ptr a(new pcl::PointCloud<pcl::PointXYZI>),
      b(new pcl::PointCloud<pcl::PointXYZI>);
  if (pcl::io::loadPCDFile(argv[1], *a) != 0 || pcl::io::loadPCDFile(argv[2], *b) != 0) return 1;

  // 1. The only line that changes in an ICP pipeline is the type.
  cfear::PointToDistributionRegistration<pcl::PointXYZI, pcl::PointXYZI> reg;
  reg.setInputSource(b);
  reg.setInputTarget(a);
  pcl::PointCloud<pcl::PointXYZI> aligned;
  reg.align(aligned);
  std::ostringstream transform;
  transform << reg.getFinalTransformation();
  std::printf("plain clouds: converged %d (%s)\n%s\n", reg.hasConverged(),
              cfear::stopReasonName(reg.getStopReason()).c_str(), transform.str().c_str());

  // 2. Surface points computed once, registered as they are.
  cfear::GridNormalEstimation<pcl::PointXYZI> features;
  features.setResolution(3.0);
  pcl::PointCloud<cfear::PointSurface>::Ptr fa(new pcl::PointCloud<cfear::PointSurface>),
      fb(new pcl::PointCloud<cfear::PointSurface>);
  features.setInputCloud(a);
  features.compute(*fa);
  features.setInputCloud(b);
  features.compute(*fb);
  cfear::PointToDistributionRegistration<cfear::PointSurface, cfear::PointSurface> surface_reg;
  surface_reg.setInputSource(fb);
  surface_reg.setInputTarget(fa);
  pcl::PointCloud<cfear::PointSurface> aligned_features;
  surface_reg.align(aligned_features);
  std::printf("surface points (%zu and %zu): converged %d\n", fa->size(), fb->size(),
              surface_reg.hasConverged());

  // 3. Keyframes at fixed poses (here: scan a at the origin, and again 0.5 m behind), with
  //    the coarse-to-fine schedule of the 2024 paper.
  cfear::RegistrationParams params;
  params.coarse_to_fine = true;
  surface_reg.setRegistrationParams(params);
  surface_reg.addKeyframe(fa, Eigen::Matrix4f::Identity());
  Eigen::Matrix4f behind = Eigen::Matrix4f::Identity();
  behind(0, 3) = -0.5f;
  pcl::PointCloud<cfear::PointSurface>::Ptr fa_behind(
      new pcl::PointCloud<cfear::PointSurface>(*fa));
  for (auto& p : *fa_behind) p.x += 0.5f;  // the same scene seen from 0.5 m behind
  surface_reg.addKeyframe(fa_behind, behind);
  surface_reg.setInputSource(fb);
  surface_reg.align(aligned_features, surface_reg.getFinalTransformation());
  std::printf("2 keyframes: converged %d, %d correspondences\n", surface_reg.hasConverged(),
              surface_reg.getResult().correspondences);
  return 0;
}
