#pragma once
// Points and surface features as numpy arrays (features.cpp), shared with the odometry's
// last-scan accessors.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/features/surface_feature.h"
#include "printed_types.h"

namespace cfear::python {

namespace py = pybind11;

// float32 (N, 4): x_m, y_m, intensity, time_offset_s; the points' own buffer (no copy).
py::array_t<float> pointsToArray(RadarPoints&& points);
// {"means": (M,2), "normals": (M,2), "covariances": (M,2,2), "num_points": (M,) int32,
//  "planarity": (M,), "mean_intensity": (M,)}, float64 unless said (a dict, printed as one).
Printed<ArrayDict> featuresToDict(const std::vector<SurfaceFeature>& features);
// Such a dict back into features ("means", "normals", "covariances" needed; the rest default);
// `what` names it in errors.
std::vector<SurfaceFeature> featuresFromDict(const py::handle& object, const std::string& what);

}  // namespace cfear::python
