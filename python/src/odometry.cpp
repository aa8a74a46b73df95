// cfear.RadarOdometry: the pipeline of cfear_odometry, scan by scan, configured as the tools
// configure it (preset for the dataset, then a config file, then key=value overrides with the
// --set names). process() releases the GIL; a mutex keeps two Python threads from running one
// pipeline at once.
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "arrays.h"
#include "bindings.h"
#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/config_text.h"
#include "cfear/odometry/radar_odometry.h"
#include "features.h"

namespace cfear::python {

namespace {

class Odometry {
 public:
  Odometry(const std::string& preset, const std::string& dataset, const std::string& config_file,
           const py::kwargs& overrides) {
    ConfigSources sources;
    sources.preset = preset;
    sources.dataset = datasetKindFromName(dataset);
    sources.config_file = config_file;
    std::vector<std::string> notices;
    config_ = layeredConfig(sources, &notices);
    // Applied one by one rather than joined into "k=v,k=v": a value may hold a comma.
    for (const auto& [key, value] : overrides)
      for (const auto& notice :
           setConfigValue(config_, key.cast<std::string>(), configValueText(value)))
        notices.push_back(notice);
    validateConfig(config_);
    for (const auto& notice : notices) PyErr_WarnEx(PyExc_DeprecationWarning, notice.c_str(), 1);
    odometry_ = std::make_unique<RadarOdometry>(config_);
  }

  ScanReport process(const PolarScan& scan) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    return odometry_->process(scan);
  }
  // The accessors copy under the lock, so they never see a scan half processed.
  Trajectory trajectory() {
    std::lock_guard<std::mutex> lock(mutex_);
    return odometry_->trajectory();
  }
  RadarPoints lastScanPoints() {
    std::lock_guard<std::mutex> lock(mutex_);
    return odometry_->lastScanPoints();
  }
  std::vector<SurfaceFeature> lastScanFeatures() {
    std::lock_guard<std::mutex> lock(mutex_);
    return odometry_->lastScanFeatures();
  }
  const OdometryConfig& config() const { return config_; }

 private:
  OdometryConfig config_;
  std::unique_ptr<RadarOdometry> odometry_;
  std::mutex mutex_;
};

}  // namespace

void bindOdometry(py::module_& m) {
  py::class_<ScanReport>(m, "ScanReport",
                         "What the odometry reports for one scan (a row of cfear_odometry's "
                         "scans.csv): the pose T_world_scan, stage times in ms, counts, the "
                         "registration's stop reason.")
      .def_readonly("timestamp_us", &ScanReport::timestamp_us,
                    "int, the scan's (mid-sweep) time in us")
      .def_property_readonly(
          "x", [](const ScanReport& r) { return r.pose.x_m; }, "float, x of T_world_scan in m")
      .def_property_readonly(
          "y", [](const ScanReport& r) { return r.pose.y_m; }, "float, y of T_world_scan in m")
      .def_property_readonly(
          "yaw", [](const ScanReport& r) { return r.pose.yaw_rad; },
          "float, the heading of T_world_scan in rad")
      .def_property_readonly(
          "pose", [](const ScanReport& r) { return matrixToArray(r.pose.matrix()); },
          "float64 (4, 4), T_world_scan as a homogeneous matrix (translation in m)")
      .def_property_readonly(
          "covariance", [](const ScanReport& r) { return covarianceToArray(r.covariance); },
          "float64 (3, 3), the registration's covariance of (x, y, yaw) (m^2, m rad, rad^2); "
          "zeros for the first scan")
      .def_property_readonly(
          "guess",
          [](const ScanReport& r) {
            return py::make_tuple(r.guess.x_m, r.guess.y_m, r.guess.yaw_rad);
          },
          "(x m, y m, yaw rad) of the constant-velocity guess the registration started from")
      .def_readonly("points", &ScanReport::points, "int, the k-strongest points kept")
      .def_readonly("features", &ScanReport::features, "int, the surface points made of them")
      .def_readonly("filter_ms", &ScanReport::filter_ms,
                    "float, the k-strongest filter's time in ms")
      .def_readonly("compensation_ms", &ScanReport::compensation_ms,
                    "float, motion compensation's time in ms")
      .def_readonly("features_ms", &ScanReport::features_ms,
                    "float, the surface points' time in ms")
      .def_readonly("registration_ms", &ScanReport::registration_ms,
                    "float, the registration's time in ms")
      .def_readonly("keyframe_ms", &ScanReport::keyframe_ms,
                    "float, adding the scan to the keyframes, in ms (0 if it did not become one)")
      .def_readonly("process_ms", &ScanReport::process_ms,
                    "float, the whole process() call in ms (the stages and the bookkeeping)")
      .def_property_readonly("total_ms", &ScanReport::totalMs, "float, the five stages' sum in ms")
      .def_readonly("outer_iterations", &ScanReport::outer_iterations,
                    "int, the registration's re-associations")
      .def_readonly("inner_iterations", &ScanReport::inner_iterations,
                    "int, its Levenberg-Marquardt steps, over all outer iterations")
      .def_readonly("correspondences", &ScanReport::correspondences,
                    "int, the matched surface-point pairs of the last outer iteration")
      .def_property_readonly(
          "stop_reason", [](const ScanReport& r) { return stopReasonName(r.reason); },
          "why the registration stopped, as scans.csv names it: 'converged', 'iteration limit', "
          "'too few correspondences', 'degenerate geometry', 'invalid input' or 'not run'")
      .def_readonly("fallback", &ScanReport::fallback,
                    "bool, the registration was rejected and the guess used")
      .def_readonly("keyframe", &ScanReport::keyframe, "bool, this scan became a keyframe")
      .def_readonly("confidence", &ScanReport::confidence,
                    "float, how far the motion from the previous scan can be trusted, 0..1 (below "
                    "0.5: low; scans.csv's confidence column)")
      .def_property_readonly("low_confidence", &ScanReport::lowConfidence,
                             "bool, confidence below 0.5")
      .def(
          "__repr__",
          [](const ScanReport& r) {
            return "<cfear.ScanReport t=" + std::to_string(r.timestamp_us) +
                   " x=" + std::to_string(r.pose.x_m) + " y=" + std::to_string(r.pose.y_m) +
                   " yaw=" + std::to_string(r.pose.yaw_rad) + " " + stopReasonName(r.reason) +
                   (r.fallback ? " fallback" : "") + (r.keyframe ? " keyframe" : "") +
                   (r.lowConfidence() ? " low-confidence" : "") + ">";
          },
          "'<cfear.ScanReport t=US x=M y=M yaw=RAD STOP_REASON [fallback] [keyframe] "
          "[low-confidence]>'");

  py::class_<Odometry>(m, "RadarOdometry",
                       "CFEAR radar odometry, as cfear_odometry runs it. preset: cfear-1, "
                       "cfear-2, cfear-3, cfear-3-p2d, cfear-ctf, cfear-ctf-s10; dataset: the "
                       "preset's dataset variant; config_file: 'key = value' lines; keyword "
                       "overrides: the --set keys (k=12, cost='p2l', ...). Raises cfear.Error "
                       "with the tools' message for an unknown key or a value out of range.")
      .def(
          py::init<const std::string&, const std::string&, const std::string&, const py::kwargs&>(),
          py::arg("preset") = "cfear-ctf-s10", py::kw_only(), py::arg("dataset") = "oxford",
          py::arg("config_file") = "",
          "The pipeline for `preset` ('cfear-ctf-s10' the default; preset_names() lists them), "
          "its dataset variant ('oxford', 'boreas', 'mulran', 'radiate'), then config_file's "
          "'key = value' lines, then the keyword overrides (the --set keys, config_keys() lists "
          "them; bools, numbers or strings). Raises cfear.Error with the tools' message for an "
          "unknown preset or key or a value out of range; a renamed key warns "
          "(DeprecationWarning).")
      .def("process", &Odometry::process, py::arg("scan"),
           "Processes the next scan (its timestamp_us must be above the previous scan's) and "
           "returns its ScanReport. Releases the GIL; raises cfear.Error naming the scan if its "
           "timestamp does not increase.")
      .def(
          "trajectory", [](Odometry& o) { return trajectoryToArrays(o.trajectory()); },
          "(timestamps int64 (N,), poses float64 (N, 4, 4)): one pose T_world_scan per scan")
      .def(
          "last_scan_points", [](Odometry& o) { return pointsToArray(o.lastScanPoints()); },
          "float32 (N, 4) x, y, intensity, time offset: the last scan's k-strongest points "
          "after motion compensation, in its own frame")
      .def(
          "last_scan_features", [](Odometry& o) { return featuresToDict(o.lastScanFeatures()); },
          "the last scan's surface points, as surface_features returns them")
      .def_property_readonly(
          "config_text", [](const Odometry& o) { return configToText(o.config()); },
          "the configuration as config.txt holds it")
      .def_property_readonly(
          "preset", [](const Odometry& o) { return o.config().preset; },
          "the preset the configuration started from, e.g. 'cfear-ctf-s10'");

  m.def("config_keys", &configKeys,
        "every configuration key (RadarOdometry's keyword overrides, --set), in config.txt's "
        "order");
  m.def("preset_names", &presetNames,
        "the published presets, the names RadarOdometry(preset=...) takes");
}

}  // namespace cfear::python
