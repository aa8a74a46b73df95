#pragma once
// Point types of the radar pipeline, registered with PCL so clouds save to PCD and work with
// PCL's algorithms.
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

namespace cfear {

// A radar detection: position in the sensor frame (z = 0 for a 2-D spinning radar), raw
// intensity (0..255) and the time of its azimuth relative to the scan timestamp (seconds,
// negative before mid-sweep), which motion compensation needs.
struct EIGEN_ALIGN16 PointRadar {
  PCL_ADD_POINT4D;
  float intensity;
  float time_offset_s;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

// An oriented surface point, CFEAR's feature (docs/method.md, step 3): the weighted mean
// of the filtered points in a grid cell, the normal (eigenvector of the smallest
// eigenvalue, towards the sensor), the 2x2 sample covariance (row-major), the number of
// points, the planarity log(1 + cond / 2), and the mean intensity of its points.
struct EIGEN_ALIGN16 PointSurface {
  PCL_ADD_POINT4D;
  PCL_ADD_NORMAL4D;
  float cov[4];
  float num_points;
  float planarity;
  float intensity;
  float pad_;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace cfear

POINT_CLOUD_REGISTER_POINT_STRUCT(
    cfear::PointSurface,
    (float, x, x)(float, y, y)(float, z, z)(float, normal_x, normal_x)(float, normal_y, normal_y)(
        float, normal_z, normal_z)(float[4], cov, cov)(float, num_points, num_points)(
        float, planarity, planarity)(float, intensity, intensity))

POINT_CLOUD_REGISTER_POINT_STRUCT(cfear::PointRadar,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(float,
                                                                                     time_offset_s,
                                                                                     time_offset_s))
