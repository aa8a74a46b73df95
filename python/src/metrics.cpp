// The evaluation on arrays of poses (the KITTI drift, ATE and RPE of cfear_eval) and the
// trajectory files the tools read and write.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/io/trajectory_io.h"

namespace cfear::python {

namespace {

py::array_t<double> segmentsToArray(const std::vector<DriftSegment>& segments) {
  const auto n = static_cast<py::ssize_t>(segments.size());
  py::array_t<double> out({n, py::ssize_t{4}});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& s = segments[static_cast<std::size_t>(i)];
    o(i, 0) = s.first_frame;
    o(i, 1) = s.length_m;
    o(i, 2) = s.translation_error;
    o(i, 3) = s.rotation_error;
  }
  return out;
}

}  // namespace

void bindMetrics(py::module_& m) {
  py::class_<DriftResult>(m, "DriftResult")
      .def_readonly("translation_percent", &DriftResult::translation_percent,
                    "mean translation drift over the segments, %")
      .def_readonly("rotation_deg_per_100m", &DriftResult::rotation_deg_per_100m)
      .def_property_readonly(
          "segments", [](const DriftResult& d) { return segmentsToArray(d.segments); },
          "float64 (S, 4): first frame, length m, translation error (fraction), rotation "
          "error (rad/m); empty when the path is shorter than the first length")
      .def("__repr__", [](const DriftResult& d) {
        return "<cfear.DriftResult " + std::to_string(d.translation_percent) + " %, " +
               std::to_string(d.rotation_deg_per_100m) + " deg/100m, " +
               std::to_string(d.segments.size()) + " segments>";
      });

  m.def(
      "kitti_drift",
      [](const py::handle& ground_truth, const py::handle& estimate, int step,
         const std::vector<double>& lengths_m, bool planar) {
        if (step < 1) throw py::value_error("step must be at least 1");
        const Trajectory gt = trajectoryFromArrays(ground_truth, py::none(), "ground_truth");
        const Trajectory est = trajectoryFromArrays(estimate, py::none(), "estimate");
        py::gil_scoped_release nogil;
        return kittiDrift(gt, est, step, lengths_m, planar);
      },
      py::arg("ground_truth"), py::arg("estimate"), py::arg("step") = 10,
      py::arg("lengths_m") = std::vector<double>{100, 200, 300, 400, 500, 600, 700, 800},
      py::arg("planar") = false,
      "The KITTI odometry drift of cfear_eval: poses (N, 4, 4) or (N, 3, 4) float64, segments "
      "of lengths_m from every step-th frame. protocol kitti: step=10; pyboreas 2-D: step=4, "
      "planar=True. Raises cfear.Error if the lengths differ.");

  m.def(
      "overall_drift",
      [](const std::vector<DriftResult>& sequences, const std::string& pooling) {
        DriftPooling p;
        if (pooling == "segments")
          p = DriftPooling::kSegments;
        else if (pooling == "sequences")
          p = DriftPooling::kSequences;
        else
          throw py::value_error("pooling: '" + pooling + "', expected 'segments' or 'sequences'");
        const DriftSummary s = overallDrift(sequences, p);
        return py::make_tuple(s.translation_percent, s.rotation_deg_per_100m, s.segments);
      },
      py::arg("sequences"), py::arg("pooling") = "segments",
      "(translation %, rotation deg/100m, segments) over several sequences: 'segments' pools "
      "them (radar_kitti_benchmark), 'sequences' averages the sequences (pyboreas)");

  py::class_<TrajectoryErrors>(m, "TrajectoryErrors")
      .def_readonly("ate_rmse_m", &TrajectoryErrors::ate_rmse_m)
      .def_readonly("rpe_mean_m", &TrajectoryErrors::rpe_mean_m)
      .def_readonly("rpe_std_m", &TrajectoryErrors::rpe_std_m)
      .def_readonly("rpe_mean_deg", &TrajectoryErrors::rpe_mean_deg)
      .def_readonly("rpe_std_deg", &TrajectoryErrors::rpe_std_deg)
      .def("__repr__", [](const TrajectoryErrors& e) {
        return "<cfear.TrajectoryErrors ATE " + std::to_string(e.ate_rmse_m) + " m, RPE " +
               std::to_string(e.rpe_mean_m) + " m " + std::to_string(e.rpe_mean_deg) + " deg>";
      });

  m.def(
      "trajectory_errors",
      [](const py::handle& ground_truth, const py::handle& estimate) {
        const Trajectory gt = trajectoryFromArrays(ground_truth, py::none(), "ground_truth");
        const Trajectory est = trajectoryFromArrays(estimate, py::none(), "estimate");
        py::gil_scoped_release nogil;
        return trajectoryErrors(gt, est);
      },
      py::arg("ground_truth"), py::arg("estimate"),
      "ATE (RMS position error, both relative to their first pose) and RPE (consecutive "
      "motions) as the authors' evaluation prints them");

  m.def(
      "read_trajectory",
      [](const std::string& path, const std::string& format) {
        Trajectory trajectory;
        {
          py::gil_scoped_release nogil;  // thousands of lines
          const TrajectoryFormat f =
              format == "auto" ? detectTrajectoryFormat(path) : trajectoryFormatFromName(format);
          trajectory = readTrajectory(path, f);
        }
        return trajectoryToArrays(trajectory);
      },
      py::arg("path"), py::arg("format") = "auto",
      "(timestamps int64 (N,), poses float64 (N, 4, 4)) from a KITTI, TUM or Boreas benchmark "
      "file ('auto': from the count of numbers per line; KITTI has no times: 0)");

  m.def(
      "write_trajectory",
      [](const std::string& path, const py::handle& timestamps_us, const py::handle& poses,
         const std::string& format) {
        const Trajectory trajectory = trajectoryFromArrays(poses, timestamps_us, "poses");
        py::gil_scoped_release nogil;
        writeTrajectory(path, trajectory, trajectoryFormatFromName(format));
      },
      py::arg("path"), py::arg("timestamps_us"), py::arg("poses"), py::arg("format") = "kitti",
      "Writes poses T_world_scan (N, 4, 4) with their times (int64 us, or None) as cfear_odometry "
      "does: 'kitti', 'tum' or 'boreas' (the pyboreas benchmark layout, T_rk_r0), atomically, "
      "with digits enough to read back the same doubles.");
}

}  // namespace cfear::python
