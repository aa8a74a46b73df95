// cfear.PolarScan: one sweep from numpy arrays, checked as the readers check a file, and back as
// read-only views of the scan's own buffers (zero copy: each view keeps the scan alive).
#include "cfear/polar_scan.h"

#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "cfear/error.h"
#include "printed_types.h"

namespace cfear::python {

namespace {

// The sweep's arrays into a PolarScan (one copy into its vectors: a PolarScan owns them), then
// the library's own consistency check, whose cfear::Error becomes a ValueError here: at this
// point the caller's arrays, not a file, are at fault.
PolarScan scanFromArrays(const ArrayArg<std::uint8_t>& intensity_object,
                         const ArrayArg<std::int64_t>& time_object,
                         const ArrayArg<double>& angle_object, double range_resolution_m,
                         double range_offset_m, const OptionalArrayArg<std::uint8_t>& valid_object,
                         const std::string& spin, const Printed<OptionalInt>& timestamp_us,
                         const std::string& name, const std::string& sensor) {
  const auto intensity = checkedArray<std::uint8_t>(intensity_object, "intensity", 2);
  const py::ssize_t azimuths = intensity.shape(0), bins = intensity.shape(1);
  const auto per_azimuth = [&](const char* what, py::ssize_t count) {
    if (count != azimuths)
      throw py::value_error(std::string(what) + ": " + std::to_string(count) + " values for " +
                            std::to_string(azimuths) + " azimuths (rows of intensity)");
  };
  const auto times = checkedArray<std::int64_t>(time_object, "azimuth_time_us", 1);
  per_azimuth("azimuth_time_us", times.shape(0));
  const auto angles = checkedArray<double>(angle_object, "azimuth_rad", 1);
  per_azimuth("azimuth_rad", angles.shape(0));

  PolarScan scan;
  scan.num_azimuths = static_cast<int>(azimuths);
  scan.num_bins = static_cast<int>(bins);
  scan.intensity.assign(intensity.data(), intensity.data() + intensity.size());
  scan.azimuth_time_us.assign(times.data(), times.data() + times.size());
  scan.azimuth_rad.assign(angles.data(), angles.data() + angles.size());
  if (valid_object.is_none()) {
    scan.valid.assign(static_cast<std::size_t>(azimuths), 1);
  } else {
    const auto valid = checkedArray<std::uint8_t>(valid_object, "valid", 1);
    per_azimuth("valid", valid.shape(0));
    scan.valid.assign(valid.data(), valid.data() + valid.size());
  }
  scan.range_resolution_m = range_resolution_m;
  scan.range_offset_m = range_offset_m;
  if (spin == "clockwise")
    scan.spin = SpinDirection::kClockwise;
  else if (spin == "counterclockwise")
    scan.spin = SpinDirection::kCounterClockwise;
  else
    throw py::value_error("spin: '" + Error::oneLine(spin) +
                          "', expected 'clockwise' or 'counterclockwise'");
  scan.name = name;
  scan.sensor = sensor;
  if (timestamp_us.is_none()) {
    scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  } else {
    // An int (or NumPy integer) of microseconds: 1.5 or "15" is a unit or type mistake.
    if (!py::isinstance<py::int_>(timestamp_us) &&
        !py::isinstance(timestamp_us, py::module_::import("numpy").attr("integer")))
      throw py::type_error("timestamp_us: expected an int of microseconds, got " +
                           std::string(py::str(py::type::of(timestamp_us).attr("__name__"))));
    try {
      scan.timestamp_us =
          py::reinterpret_borrow<py::object>(timestamp_us).attr("__index__")().cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw py::value_error("timestamp_us: outside the int64 range");
    }
  }
  try {
    validatePolarScan(scan, "PolarScan");
  } catch (const Error& e) {
    throw py::value_error(e.what());
  }
  return scan;
}

// The Python object that holds `scan`, for a view to keep alive: pybind11 finds the instance
// a registered pointer belongs to. (Taking `py::object self` instead would print `object` as
// the getter's type in help().)
py::object owner(const PolarScan& scan) {
  return py::cast(&scan, py::return_value_policy::reference);
}

}  // namespace

void bindPolarScan(py::module_& m) {
  py::class_<PolarScan>(m, "PolarScan",
                        "One 360-degree sweep of a spinning radar: azimuths x range bins of "
                        "uint8 intensity, each azimuth's time (us) and angle (rad).")
      .def(py::init(&scanFromArrays), py::arg("intensity"), py::arg("azimuth_time_us"),
           py::arg("azimuth_rad"), py::arg("range_resolution_m"), py::kw_only(),
           py::arg("range_offset_m") = 0.0, py::arg("valid") = py::none(),
           py::arg("spin") = "clockwise", py::arg("timestamp_us") = py::none(),
           py::arg("name") = "", py::arg("sensor") = "",
           "A scan from C-contiguous arrays: intensity uint8 (azimuths, bins), azimuth_time_us "
           "int64 (azimuths,) strictly increasing, azimuth_rad float64 (azimuths,) in [0, 2pi), "
           "valid uint8 (azimuths,) (default all 1). timestamp_us defaults to mid-sweep. The "
           "arrays are copied once. range_resolution_m: metres per bin (0.001 to 100); "
           "range_offset_m: added to every range (m); spin: 'clockwise' or 'counterclockwise'; "
           "timestamp_us: an int of us. Raises TypeError for a wrong dtype or type (naming the "
           "argument), ValueError for a wrong shape, a non-contiguous array or inconsistent "
           "values (times not increasing, an angle outside [0, 2pi), ...).")
      .def_property_readonly(
          "intensity",
          [](const PolarScan& s) {
            return readOnlyView(s.intensity.data(), {s.num_azimuths, s.num_bins}, owner(s));
          },
          "uint8 (azimuths, bins), a read-only view of the scan (no copy)")
      .def_property_readonly(
          "azimuth_time_us",
          [](const PolarScan& s) {
            return readOnlyView(s.azimuth_time_us.data(), {s.num_azimuths}, owner(s));
          },
          "int64 (azimuths,), each azimuth's acquisition time in us (read-only view)")
      .def_property_readonly(
          "azimuth_rad",
          [](const PolarScan& s) {
            return readOnlyView(s.azimuth_rad.data(), {s.num_azimuths}, owner(s));
          },
          "float64 (azimuths,), each azimuth's angle in rad (read-only view)")
      .def_property_readonly(
          "valid",
          [](const PolarScan& s) {
            return readOnlyView(s.valid.data(), {s.num_azimuths}, owner(s));
          },
          "uint8 (azimuths,), 1 where measured, 0 where the sensor interpolated (read-only view)")
      .def_readonly("num_azimuths", &PolarScan::num_azimuths,
                    "int, the azimuths of the sweep (rows of intensity)")
      .def_readonly("num_bins", &PolarScan::num_bins, "int, range bins per azimuth (columns)")
      .def_readonly("range_resolution_m", &PolarScan::range_resolution_m,
                    "float, metres per range bin")
      .def_readonly("range_offset_m", &PolarScan::range_offset_m,
                    "float, metres added to every range (Boreas: -0.31 m, as pyboreas)")
      .def_readonly("timestamp_us", &PolarScan::timestamp_us,
                    "int, the scan's time in us (mid-sweep unless given)")
      .def_readonly("name", &PolarScan::name, "the dataset's own name for the scan (file stem)")
      .def_readonly("sensor", &PolarScan::sensor,
                    "the radar's model, e.g. 'CTS350-X' ('' if unknown)")
      .def_property_readonly(
          "spin",
          [](const PolarScan& s) {
            return s.spin == SpinDirection::kClockwise ? "clockwise" : "counterclockwise";
          },
          "'clockwise' or 'counterclockwise': the direction the azimuth angle advances")
      .def_property_readonly("sweep_duration_s", &PolarScan::sweepDuration_s,
                             "float, the time of one full sweep in s (first to last azimuth, "
                             "extended by one azimuth's share; 0 for fewer than 2 azimuths)")
      .def_property_readonly(
          "ranges_m",
          [](const PolarScan& s) {
            py::array_t<double> ranges(s.num_bins);
            auto out = ranges.mutable_unchecked<1>();
            for (int b = 0; b < s.num_bins; ++b) out(b) = s.binRange_m(b);
            return ranges;
          },
          "float64 (bins,), the range of each bin centre in m (a new array)")
      .def(
          "__repr__",
          [](const PolarScan& s) {
            return "<cfear.PolarScan " + (s.name.empty() ? std::string() : s.name + " ") +
                   std::to_string(s.num_azimuths) + " x " + std::to_string(s.num_bins) + ", " +
                   std::to_string(s.range_resolution_m) +
                   " m/bin, t=" + std::to_string(s.timestamp_us) + " us>";
          },
          "'<cfear.PolarScan NAME AZIMUTHS x BINS, RES m/bin, t=US us>'");
}

}  // namespace cfear::python
