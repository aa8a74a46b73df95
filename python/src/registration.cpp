// cfear.register_features: CFEAR's registration of one scan's surface points to another's (a
// single keyframe at the origin), with the odometry's registration settings for a preset and
// the same --set overrides; the result carries its covariance and stop reason.
#include <pybind11/stl.h>

#include <cmath>

#include "arrays.h"
#include "bindings.h"
#include "cfear/odometry/config_text.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "features.h"
#include "printed_types.h"

namespace cfear::python {

void bindRegistration(py::module_& m) {
  py::class_<RegistrationResult>(m, "RegistrationResult",
                                 "The pose of the source in the target's frame and how the "
                                 "registration got there, as register_features returns it (not "
                                 "made directly).")
      .def_property_readonly(
          "x", [](const RegistrationResult& r) { return r.pose.x_m; },
          "float, x of T_target_source in m")
      .def_property_readonly(
          "y", [](const RegistrationResult& r) { return r.pose.y_m; },
          "float, y of T_target_source in m")
      .def_property_readonly(
          "yaw", [](const RegistrationResult& r) { return r.pose.yaw_rad; },
          "float, the rotation of T_target_source in rad")
      .def_property_readonly(
          "pose", [](const RegistrationResult& r) { return matrixToArray(r.pose.matrix()); },
          "float64 (4, 4), T_target_source as a homogeneous matrix (translation in m)")
      .def_readonly("converged", &RegistrationResult::converged,
                    "bool, the registration converged (else the pose is the guess)")
      .def_property_readonly(
          "stop_reason", [](const RegistrationResult& r) { return stopReasonName(r.reason); },
          "why it stopped: 'converged', 'iteration limit', 'too few correspondences', "
          "'degenerate geometry', 'invalid input' or 'not run'")
      .def_property_readonly(
          "covariance", [](const RegistrationResult& r) { return covarianceToArray(r.covariance); },
          "float64 (3, 3), the covariance of (x, y, yaw) (m^2, m rad, rad^2)")
      .def_readonly("outer_iterations", &RegistrationResult::outer_iterations,
                    "int, the re-associations")
      .def_readonly("inner_iterations", &RegistrationResult::inner_iterations,
                    "int, the Levenberg-Marquardt steps, over all outer iterations")
      .def_readonly("correspondences", &RegistrationResult::correspondences,
                    "int, the matched surface-point pairs of the last outer iteration")
      .def_readonly("cost", &RegistrationResult::cost,
                    "float, the final cost, 1/2 sum of w L(s) over the correspondences (w their "
                    "weights, L the robust loss, s the residuals)")
      .def(
          "__repr__",
          [](const RegistrationResult& r) {
            return "<cfear.RegistrationResult x=" + std::to_string(r.pose.x_m) +
                   " y=" + std::to_string(r.pose.y_m) + " yaw=" + std::to_string(r.pose.yaw_rad) +
                   " " + stopReasonName(r.reason) + ">";
          },
          "'<cfear.RegistrationResult x=M y=M yaw=RAD STOP_REASON>'");

  m.def(
      "register_features",
      [](const Printed<ArrayDict>& source_object, const Printed<ArrayDict>& target_object,
         const std::tuple<double, double, double>& guess, const std::string& preset,
         const std::string& dataset, const py::kwargs& overrides) {
        OdometryConfig config = presetConfig(preset, datasetKindFromName(dataset));
        for (const auto& [key, value] : overrides)
          setConfigValue(config, key.cast<std::string>(), configValueText(value));
        validateConfig(config);
        const auto source = featuresFromDict(source_object, "source");
        const auto target = featuresFromDict(target_object, "target");
        const Se2 start{std::get<0>(guess), std::get<1>(guess), std::get<2>(guess)};
        if (!std::isfinite(start.x_m) || !std::isfinite(start.y_m) || !std::isfinite(start.yaw_rad))
          throw py::value_error("guess: (x, y, yaw) must be finite");
        py::gil_scoped_release nogil;
        const Keyframe keyframe(target, Se2::identity(), config.registration);
        return registerToKeyframes(source, {keyframe.view()}, start, config.registration);
      },
      py::arg("source"), py::arg("target"), py::arg("guess") = std::make_tuple(0.0, 0.0, 0.0),
      py::kw_only(), py::arg("preset") = "cfear-ctf-s10", py::arg("dataset") = "oxford",
      "Registers the surface points `source` to `target` (dicts as surface_features returns), "
      "from guess (x, y, yaw) of the source in the target's frame, with the registration "
      "settings of the preset and keyword overrides (the --set keys: cost='p2l', ...); guess "
      "in m, m, rad. Returns a RegistrationResult. Raises TypeError or ValueError naming "
      "source or target for a dict without 'means', 'normals', 'covariances' of matching "
      "shapes or with NaN entries, ValueError for a guess that is not finite, cfear.Error for "
      "an unknown preset or key or a value out of range.");
}

}  // namespace cfear::python
