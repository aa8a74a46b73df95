// An ICP user's code as PCL's "How to use iterative closest point" tutorial has it, with one
// change: REGISTRATION, the type name. CMake builds it with pcl::IterativeClosestPoint (proof
// that the code is PCL's) and with cfear::PointToDistributionRegistration, which must recover
// the known motion (0.8, -0.6) m.
#include <cfear/pcl/point_to_distribution_registration.h>
#include <pcl/registration/icp.h>

#include <cmath>
#include <cstdio>

#include "room.h"

int main() {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_in = roomSeenFrom(0.8, -0.6);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_out = roomSeenFrom(0.0, 0.0);

  REGISTRATION<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(cloud_in);
  icp.setInputTarget(cloud_out);
  icp.setMaxCorrespondenceDistance(2.0);
  icp.setMaximumIterations(50);
  icp.setTransformationEpsilon(1e-8);
  icp.setEuclideanFitnessEpsilon(1e-6);

  pcl::PointCloud<pcl::PointXYZ> Final;
  icp.align(Final);

  std::printf("has converged: %d score: %g\n", icp.hasConverged(), icp.getFitnessScore());
  const Eigen::Matrix4f T = icp.getFinalTransformation();
  std::printf("x %.3f y %.3f\n", T(0, 3), T(1, 3));
  return icp.hasConverged() && std::abs(T(0, 3) - 0.8f) < 0.03f && std::abs(T(1, 3) + 0.6f) < 0.03f
             ? 0
             : 1;
}
