// An NDT user's code as PCL's "How to use Normal Distributions Transform" tutorial has it
// (without its voxel filter), with one change: REGISTRATION, the type name. CMake builds it
// with pcl::NormalDistributionsTransform (proof that the code is PCL's) and with
// cfear::PointToDistributionRegistration, which must recover the known motion (1.2, 0.5) m
// from the tutorial's kind of initial guess.
#include <cfear/pcl/point_to_distribution_registration.h>
#include <pcl/registration/ndt.h>

#include <cmath>
#include <cstdio>

#include "room.h"

int main() {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input_cloud = roomSeenFrom(1.2, 0.5);
  pcl::PointCloud<pcl::PointXYZ>::Ptr target_cloud = roomSeenFrom(0.0, 0.0);

  REGISTRATION<pcl::PointXYZ, pcl::PointXYZ> ndt;
  ndt.setTransformationEpsilon(0.01);
  ndt.setStepSize(0.1);
  ndt.setResolution(3.0);
  ndt.setMaximumIterations(35);
  ndt.setInputSource(input_cloud);
  ndt.setInputTarget(target_cloud);

  Eigen::AngleAxisf init_rotation(0.01f, Eigen::Vector3f::UnitZ());
  Eigen::Translation3f init_translation(1.0f, 0.4f, 0.0f);
  Eigen::Matrix4f init_guess = (init_translation * init_rotation).matrix();

  pcl::PointCloud<pcl::PointXYZ>::Ptr output_cloud(new pcl::PointCloud<pcl::PointXYZ>);
  ndt.align(*output_cloud, init_guess);

  std::printf("converged: %d score: %g iterations: %d\n", ndt.hasConverged(), ndt.getFitnessScore(),
              ndt.getFinalNumIteration());
  const Eigen::Matrix4f T = ndt.getFinalTransformation();
  std::printf("x %.3f y %.3f\n", T(0, 3), T(1, 3));
  return ndt.hasConverged() && std::abs(T(0, 3) - 1.2f) < 0.03f && std::abs(T(1, 3) - 0.5f) < 0.03f
             ? 0
             : 1;
}
