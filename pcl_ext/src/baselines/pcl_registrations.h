#pragma once
// The configured PCL registration objects behind makePclMatcher, one translation unit per
// family (PCL's template bodies are slow to compile; split, they build in parallel).
#include <pcl/point_types.h>
#include <pcl/registration/registration.h>

#include "cfear/baselines/pcl_baseline_matcher.h"

namespace cfear::baselines {

using Registration = pcl::Registration<pcl::PointXYZ, pcl::PointXYZ, float>;

Registration::Ptr makeIcp(const PclMatcherParams& params);
Registration::Ptr makeGicp(const PclMatcherParams& params);
Registration::Ptr makeNdt(const PclMatcherParams& params);
Registration::Ptr makeNdt2d(const PclMatcherParams& params);

}  // namespace cfear::baselines
