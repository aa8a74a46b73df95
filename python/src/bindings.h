#pragma once
// The parts of the module cfear._cfear, one per file, each adding its classes and functions.
#include <pybind11/pybind11.h>

namespace cfear::python {

namespace py = pybind11;

void bindPolarScan(py::module_& m);     // polar_scan.cpp: PolarScan from numpy and back
void bindSequences(py::module_& m);     // sequences.cpp: open_dataset, simulate
void bindOdometry(py::module_& m);      // odometry.cpp: RadarOdometry, ScanReport
void bindFeatures(py::module_& m);      // features.cpp: k-strongest points, surface features
void bindMetrics(py::module_& m);       // metrics.cpp: drift, ATE/RPE, trajectory files
void bindRegistration(py::module_& m);  // registration.cpp: two feature sets

}  // namespace cfear::python
