// ICP and GICP as a PCL user would set them up for a planar radar.
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include "pcl_registrations.h"

namespace cfear::baselines {

Registration::Ptr makeIcp(const PclMatcherParams& params) {
  auto icp = pcl::make_shared<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  // The scan is planar: estimate (x, y, yaw) only, as PCL's 2-D estimator does, instead of
  // an SVD over three axes of which one carries no information.
  icp->setTransformationEstimation(
      pcl::make_shared<
          pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>>());
  icp->setMaxCorrespondenceDistance(params.max_correspondence_m);
  icp->setMaximumIterations(params.max_iterations);
  icp->setTransformationEpsilon(params.transformation_epsilon);
  icp->setEuclideanFitnessEpsilon(1e-6);
  return icp;
}

Registration::Ptr makeGicp(const PclMatcherParams& params) {
  auto gicp =
      pcl::make_shared<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  gicp->setMaxCorrespondenceDistance(params.max_correspondence_m);
  gicp->setMaximumIterations(params.max_iterations);
  gicp->setTransformationEpsilon(params.transformation_epsilon);
  gicp->setEuclideanFitnessEpsilon(1e-6);
  return gicp;  // 20 neighbours per covariance and 20 BFGS iterations: PCL's defaults
}

}  // namespace cfear::baselines
