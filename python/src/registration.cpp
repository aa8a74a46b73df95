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

namespace cfear::python {

void bindRegistration(py::module_& m) {
  py::class_<RegistrationResult>(m, "RegistrationResult",
                                 "The pose of the source in the target's frame and how the "
                                 "registration got there.")
      .def_property_readonly("x", [](const RegistrationResult& r) { return r.pose.x_m; })
      .def_property_readonly("y", [](const RegistrationResult& r) { return r.pose.y_m; })
      .def_property_readonly("yaw", [](const RegistrationResult& r) { return r.pose.yaw_rad; })
      .def_property_readonly(
          "pose", [](const RegistrationResult& r) { return matrixToArray(r.pose.matrix()); },
          "float64 (4, 4), T_target_source")
      .def_readonly("converged", &RegistrationResult::converged)
      .def_property_readonly("stop_reason",
                             [](const RegistrationResult& r) { return stopReasonName(r.reason); })
      .def_property_readonly(
          "covariance", [](const RegistrationResult& r) { return covarianceToArray(r.covariance); },
          "float64 (3, 3), of (x, y, yaw)")
      .def_readonly("outer_iterations", &RegistrationResult::outer_iterations)
      .def_readonly("inner_iterations", &RegistrationResult::inner_iterations)
      .def_readonly("correspondences", &RegistrationResult::correspondences)
      .def_readonly("cost", &RegistrationResult::cost)
      .def("__repr__", [](const RegistrationResult& r) {
        return "<cfear.RegistrationResult x=" + std::to_string(r.pose.x_m) +
               " y=" + std::to_string(r.pose.y_m) + " yaw=" + std::to_string(r.pose.yaw_rad) + " " +
               stopReasonName(r.reason) + ">";
      });

  m.def(
      "register_features",
      [](const py::handle& source_object, const py::handle& target_object,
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
      "settings of the preset and keyword overrides (the --set keys: cost='p2l', ...).");
}

}  // namespace cfear::python
