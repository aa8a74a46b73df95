#pragma once
// The bounds of the kernels' parameters, in one place: the kernels refuse values outside them
// (validateKStrongestParams, validateSurfaceFeatureParams, validateAzimuthPeakParams, where
// the C++, PCL and Python users meet them) and the configuration file's keys take the same
// (odometry/config_text.cpp). Private to the library: not installed.
#include <string>

#include "cfear/error.h"

namespace cfear::bounds {

struct ParamBounds {
  double lo, hi;
  const char* text;  // as the error says it, with the unit
};

// KStrongestParams
inline constexpr ParamBounds kK{1, 4096, "[1, 4096]"};
inline constexpr ParamBounds kZmin{0, 255, "[0, 255]"};
inline constexpr ParamBounds kMinDistance{0, 1000, "[0, 1000] m"};
// SurfaceFeatureParams: a NaN condition or eigenvalue bound would switch the feature tests
// off, a cell of 1e-300 m overflow the grid.
inline constexpr ParamBounds kGridResolution{0.05, 100, "[0.05, 100] m"};
inline constexpr ParamBounds kMinPointsPerCell{2, 100000, "[2, 100000]"};
inline constexpr ParamBounds kIntensityOffset{0, 255, "[0, 255]"};
inline constexpr ParamBounds kMaxCondition{1, 1e15, "[1, 1e15]"};
inline constexpr ParamBounds kMinEigenProduct{0, 1e6, "[0, 1e6]"};
// AzimuthPeakParams (the configuration's slide_peak_separation_m)
inline constexpr ParamBounds kPeakSeparation{0, 100, "[0, 100] m"};

// Throws "<what> must be within <bounds>" unless lo <= value <= hi (NaN is outside). The
// kernels check on every scan: the name stays a C string, so nothing is allocated unless it
// throws (tests/odometry/test_no_allocation.cpp).
inline void requireWithin(double value, const ParamBounds& b, const char* what) {
  if (!(value >= b.lo && value <= b.hi))
    throw Error("", std::string(what) + " must be within " + b.text);
}

}  // namespace cfear::bounds
