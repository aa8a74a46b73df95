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

}  // namespace cfear

POINT_CLOUD_REGISTER_POINT_STRUCT(cfear::PointRadar,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity, intensity)(
                                      float, time_offset_s, time_offset_s))
