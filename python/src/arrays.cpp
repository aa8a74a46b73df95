#include "arrays.h"

#include <cstring>

namespace cfear::python {

std::string shapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) {
    if (d) text += ", ";
    text += std::to_string(array.shape(d));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

void checkArrayObject(const py::handle& object, const std::string& what) {
  if (!py::isinstance<py::array>(object))
    throw py::type_error(what + ": expected a numpy array, got " +
                         py::str(py::type::of(object).attr("__name__")).cast<std::string>());
}

void throwWrongDtype(const py::array& array, const std::string& what, const char* expected) {
  throw py::type_error(what + ": dtype " + py::str(array.dtype()).cast<std::string>() +
                       ", expected " + expected);
}

void checkLayout(const py::array& array, const std::string& what, int ndim) {
  if (array.ndim() != ndim)
    throw py::value_error(what + ": shape " + shapeText(array) + ", expected " +
                          std::to_string(ndim) + " dimension" + (ndim == 1 ? "" : "s"));
  if (!(array.flags() & py::array::c_style))
    throw py::value_error(what + ": not C-contiguous (pass numpy.ascontiguousarray(...))");
}

py::array_t<double> matrixToArray(const Eigen::Matrix4d& pose) {
  py::array_t<double> matrix({py::ssize_t{4}, py::ssize_t{4}});
  auto out = matrix.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = pose(r, c);
  return matrix;
}

py::array_t<double> covarianceToArray(const Eigen::Matrix3d& covariance) {
  py::array_t<double> matrix({py::ssize_t{3}, py::ssize_t{3}});
  auto out = matrix.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = covariance(r, c);
  return matrix;
}

std::string configValueText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::repr(value).cast<std::string>();
}

py::array_t<double> posesToArray(const Trajectory& trajectory) {
  const auto n = static_cast<py::ssize_t>(trajectory.size());
  py::array_t<double> poses({n, py::ssize_t{4}, py::ssize_t{4}});
  auto out = poses.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out(i, r, c) = trajectory[i].pose(r, c);
  return poses;
}

py::array_t<std::int64_t> timestampsToArray(const Trajectory& trajectory) {
  py::array_t<std::int64_t> stamps(static_cast<py::ssize_t>(trajectory.size()));
  auto out = stamps.mutable_unchecked<1>();
  for (std::size_t i = 0; i < trajectory.size(); ++i) out(i) = trajectory[i].timestamp_us;
  return stamps;
}

TrajectoryArrays trajectoryToArrays(const Trajectory& trajectory) {
  return {timestampsToArray(trajectory), posesToArray(trajectory)};
}

Trajectory trajectoryFromArrays(const py::handle& poses_object, const py::handle& timestamps_us,
                                const std::string& what) {
  const auto poses = checkedArray<double>(poses_object, what, 3);
  const py::ssize_t rows = poses.shape(1);
  if ((rows != 4 && rows != 3) || poses.shape(2) != 4)
    throw py::value_error(what + ": shape " + shapeText(poses) +
                          ", expected (N, 4, 4) or (N, 3, 4) poses");
  const py::ssize_t n = poses.shape(0);
  Trajectory trajectory(static_cast<std::size_t>(n));
  const auto in = poses.unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < 4; ++c) trajectory[i].pose(r, c) = in(i, r, c);
  if (!timestamps_us.is_none()) {
    const std::string stamps_what = what + " timestamps";
    const auto stamps = checkedArray<std::int64_t>(timestamps_us, stamps_what, 1);
    if (stamps.shape(0) != n)
      throw py::value_error(stamps_what + ": " + std::to_string(stamps.shape(0)) +
                            " timestamps for " + std::to_string(n) + " poses");
    const auto t = stamps.unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) trajectory[i].timestamp_us = t(i);
  }
  return trajectory;
}

}  // namespace cfear::python
