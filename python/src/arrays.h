#pragma once
// numpy arrays in and out. Arrays coming in are checked, not converted: a wrong dtype is a
// TypeError, a wrong shape or a non-C-contiguous array a ValueError, each one line naming the
// argument ("intensity: dtype float64, expected uint8"), the way the tools name a file.
// Arrays going out either view memory that a Python object keeps alive (zero copy) or own a
// moved C++ buffer through a capsule.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "cfear/pose.h"

namespace cfear::python {

namespace py = pybind11;

// Shape "(400, 3768)" for messages.
std::string shapeText(const py::array& array);
// The checks of checkedArray, for a dtype already known to be wrong or right.
void checkArrayObject(const py::handle& object, const std::string& what);
[[noreturn]] void throwWrongDtype(const py::array& array, const std::string& what,
                                  const char* expected);
void checkLayout(const py::array& array, const std::string& what, int ndim);

// `object` as a C-contiguous array of T with `ndim` dimensions; throws TypeError (not an array,
// another dtype) or ValueError (dimensions, layout) naming `what`. Never copies.
template <typename T>
py::array_t<T> checkedArray(const py::handle& object, const std::string& what, int ndim) {
  checkArrayObject(object, what);
  const auto array = py::reinterpret_borrow<py::array>(object);
  if (!py::isinstance<py::array_t<T>>(array))
    throwWrongDtype(array, what, py::str(py::dtype::of<T>()).cast<std::string>().c_str());
  checkLayout(array, what, ndim);
  return py::reinterpret_borrow<py::array_t<T>>(object);
}

// A read-only view of `data` (shape, C order) whose lifetime `owner` guarantees.
template <typename T>
py::array_t<T> readOnlyView(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array_t<T> view(shape, data, owner);
  view.attr("flags").attr("writeable") = false;
  return view;
}

// A trajectory as (timestamps int64 (N,), poses float64 (N,4,4)); a std::tuple of array_t so
// that signatures print both arrays' types.
using TrajectoryArrays = std::tuple<py::array_t<std::int64_t>, py::array_t<double>>;
TrajectoryArrays trajectoryToArrays(const Trajectory& trajectory);
py::array_t<double> matrixToArray(const Eigen::Matrix4d& pose);            // (4, 4)
py::array_t<double> covarianceToArray(const Eigen::Matrix3d& covariance);  // (3, 3)
// A Python keyword value as the text of a --set value: bools as true/false, numbers as
// Python prints them (repr round-trips a float exactly), strings as they are.
std::string configValueText(const py::handle& value);
py::array_t<double> posesToArray(const Trajectory& trajectory);
py::array_t<std::int64_t> timestampsToArray(const Trajectory& trajectory);
// Poses (N,4,4) or (N,3,4) (KITTI rows; the last row is taken as 0 0 0 1) float64 and optional
// timestamps (N,) int64 (None: 0) into a Trajectory; the errors as checkedArray's.
Trajectory trajectoryFromArrays(const py::handle& poses, const py::handle& timestamps_us,
                                const std::string& what);

}  // namespace cfear::python
