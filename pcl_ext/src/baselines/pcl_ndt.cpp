// 3-D NDT on z = 0 clouds and PCL's 2-D NDT, as a PCL user would set them up for a radar.
#include <pcl/registration/ndt.h>
#include <pcl/registration/ndt_2d.h>

#include <cmath>

#include "pcl_registrations.h"

namespace cfear::baselines {

Registration::Ptr makeNdt(const PclMatcherParams& params) {
  auto ndt = pcl::make_shared<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>>();
  ndt->setResolution(static_cast<float>(params.cell_m));
  ndt->setStepSize(0.1);  // PCL's tutorial value (the More-Thuente line search's max step)
  ndt->setMaximumIterations(params.max_iterations);
  // 3-D NDT compares the norm of its step, not its square, with this.
  ndt->setTransformationEpsilon(std::sqrt(params.transformation_epsilon));
  return ndt;
}

Registration::Ptr makeNdt2d(const PclMatcherParams& params) {
  auto ndt = pcl::make_shared<pcl::NormalDistributionsTransform2D<pcl::PointXYZ, pcl::PointXYZ>>();
  // The default grid is +-20 m around the origin, a tenth of a radar scan: centre it on the
  // target frame's origin and make it cover the whole range.
  const float half = static_cast<float>(params.grid_half_extent_m),
              step = static_cast<float>(params.cell_m);
  ndt->setGridCentre(Eigen::Vector2f(0, 0));
  ndt->setGridExtent(Eigen::Vector2f(half, half));
  ndt->setGridStep(Eigen::Vector2f(step, step));
  ndt->setMaximumIterations(params.max_iterations);
  ndt->setTransformationEpsilon(params.transformation_epsilon);
  // Both must hold to stop early; the cosine is computed from float matrices, so an angle
  // much below 1e-3 rad would never register as small.
  ndt->setTransformationRotationEpsilon(std::cos(1e-3));
  // Its Newton steps have no line search; a damped step is the one remedy PCL offers.
  ndt->setOptimizationStepSize(params.ndt2d_step_size);
  return ndt;
}

}  // namespace cfear::baselines
