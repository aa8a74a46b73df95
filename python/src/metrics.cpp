// The evaluation on arrays of poses (the KITTI drift, ATE and RPE of cfear_eval) and the
// trajectory files the tools read and write.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/io/trajectory_io.h"
#include "printed_types.h"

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
  py::class_<DriftResult>(m, "DriftResult",
                          "The KITTI odometry drift of one sequence, as kitti_drift returns it "
                          "(not made directly): the mean translation and rotation error over "
                          "segments of 100 to 800 m, and the segments. The figures are NaN when "
                          "there is no segment (the path is shorter than the first length).")
      .def_readonly("translation_percent", &DriftResult::translation_percent,
                    "float, the mean translation drift over the segments, % (NaN: no segment)")
      .def_readonly("rotation_deg_per_100m", &DriftResult::rotation_deg_per_100m,
                    "float, the mean rotation drift over the segments, deg per 100 m (NaN: no "
                    "segment)")
      .def_property_readonly(
          "segments", [](const DriftResult& d) { return segmentsToArray(d.segments); },
          "float64 (S, 4): first frame, length m, translation error (fraction), rotation "
          "error (rad/m); empty when the path is shorter than the first length")
      .def(
          "__repr__",
          [](const DriftResult& d) {
            return "<cfear.DriftResult " + std::to_string(d.translation_percent) + " %, " +
                   std::to_string(d.rotation_deg_per_100m) + " deg/100m, " +
                   std::to_string(d.segments.size()) + " segments>";
          },
          "'<cfear.DriftResult T %, R deg/100m, S segments>'");

  m.def(
      "kitti_drift",
      [](const ArrayArg<double>& ground_truth, const ArrayArg<double>& estimate, int step,
         const std::vector<double>& lengths_m, bool planar) {
        if (step < 1) throw py::value_error("step must be at least 1");
        const Trajectory gt = trajectoryFromArrays(ground_truth, py::none(), "ground_truth");
        const Trajectory est = trajectoryFromArrays(estimate, py::none(), "estimate");
        py::gil_scoped_release nogil;
        return kittiDrift(gt, est, step, lengths_m, planar);
      },
      py::arg("ground_truth"), py::arg("estimate"), py::arg("step") = 10,
      py::arg("lengths_m") = std::vector<double>{100, 200, 300, 400, 500, 600, 700, 800},
      // noconvert: pybind11 would read None (or 0, 2.5, an array) as a bool by its truth.
      py::arg("planar").noconvert() = false,
      "The KITTI odometry drift of cfear_eval as a DriftResult: ground_truth and estimate are "
      "poses T_world_scan float64 (N, 4, 4) or (N, 3, 4), one per scan, m; segments of each "
      "of lengths_m (m, of ground-truth path) from every step-th frame. protocol kitti: "
      "step=10; pyboreas 2-D: step=4, planar=True (the error projected to x, y, yaw). Raises "
      "TypeError or ValueError naming the array for a wrong dtype or shape, ValueError for "
      "step < 1, cfear.Error if the two differ in length, a pose is not rigid or a length is "
      "outside (0, 1e6] m.");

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
        return std::make_tuple(s.translation_percent, s.rotation_deg_per_100m, s.segments);
      },
      py::arg("sequences"), py::arg("pooling") = "segments",
      "(translation %, rotation deg/100m, segments) over several sequences' DriftResults: "
      "'segments' pools their segments (radar_kitti_benchmark), 'sequences' averages the "
      "sequences' own figures (pyboreas). NaN figures when no sequence has a segment; raises "
      "ValueError for another pooling.");

  py::class_<TrajectoryErrors>(m, "TrajectoryErrors",
                               "ATE and RPE of an estimate against the ground truth, as "
                               "trajectory_errors returns them (not made directly). ATE: the "
                               "RMS position error with both trajectories relative to their "
                               "first pose (no further alignment); RPE: of consecutive-frame "
                               "motions, E = dGT^-1 dEst, by |t(E)| and E's rotation angle.")
      .def_readonly("ate_rmse_m", &TrajectoryErrors::ate_rmse_m, "float, the RMS position error, m")
      .def_readonly("rpe_mean_m", &TrajectoryErrors::rpe_mean_m,
                    "float, the mean translation error of a frame-to-frame motion, m")
      .def_readonly("rpe_std_m", &TrajectoryErrors::rpe_std_m,
                    "float, the standard deviation of those, m")
      .def_readonly("rpe_mean_deg", &TrajectoryErrors::rpe_mean_deg,
                    "float, the mean rotation error of a frame-to-frame motion, deg")
      .def_readonly("rpe_std_deg", &TrajectoryErrors::rpe_std_deg,
                    "float, the standard deviation of those, deg")
      .def(
          "__repr__",
          [](const TrajectoryErrors& e) {
            return "<cfear.TrajectoryErrors ATE " + std::to_string(e.ate_rmse_m) + " m, RPE " +
                   std::to_string(e.rpe_mean_m) + " m " + std::to_string(e.rpe_mean_deg) + " deg>";
          },
          "'<cfear.TrajectoryErrors ATE M m, RPE M m DEG deg>'");

  m.def(
      "trajectory_errors",
      [](const ArrayArg<double>& ground_truth, const ArrayArg<double>& estimate) {
        const Trajectory gt = trajectoryFromArrays(ground_truth, py::none(), "ground_truth");
        const Trajectory est = trajectoryFromArrays(estimate, py::none(), "estimate");
        py::gil_scoped_release nogil;
        return trajectoryErrors(gt, est);
      },
      py::arg("ground_truth"), py::arg("estimate"),
      "ATE (RMS position error, both relative to their first pose) and RPE (consecutive "
      "motions) as the authors' evaluation prints them, as a TrajectoryErrors: ground_truth "
      "and estimate are poses float64 (N, 4, 4) or (N, 3, 4), m. Raises TypeError or "
      "ValueError naming the array for a wrong dtype or shape, cfear.Error if the two differ "
      "in length, are empty or hold a pose that is not rigid.");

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
      "(timestamps int64 (N,) us, poses T_world_scan float64 (N, 4, 4)) from a KITTI, TUM or "
      "Boreas benchmark file; format 'auto', 'kitti', 'tum' or 'boreas' ('auto': from the "
      "count of numbers per line; KITTI has no times: 0). Raises cfear.Error naming the file "
      "(and line) for a missing, empty or malformed file.");

  m.def(
      "write_trajectory",
      [](const std::string& path, const OptionalArrayArg<std::int64_t>& timestamps_us,
         const ArrayArg<double>& poses, const std::string& format) {
        const Trajectory trajectory = trajectoryFromArrays(poses, timestamps_us, "poses");
        py::gil_scoped_release nogil;
        writeTrajectory(path, trajectory, trajectoryFormatFromName(format));
      },
      py::arg("path"), py::arg("timestamps_us"), py::arg("poses"), py::arg("format") = "kitti",
      "Writes poses T_world_scan float64 (N, 4, 4) or (N, 3, 4) with their times (int64 (N,) "
      "us, or None: 0) as cfear_odometry does: format 'kitti', 'tum' or 'boreas' (the pyboreas "
      "benchmark layout, T_rk_r0), atomically, with digits enough to read back the same "
      "doubles. Raises TypeError or ValueError naming the array for a wrong dtype or shape, "
      "cfear.Error naming the file for no poses, a pose that is not rigid or too far out, "
      "times that do not increase (tum, boreas), or a file that cannot be written; nothing is "
      "written then.");
}

}  // namespace cfear::python
