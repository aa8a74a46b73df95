// The k-strongest filter and the grid surface points of a scan as arrays, for plotting: the
// same kernels the odometry runs (cfear/features/).
#include "features.h"

#include "arrays.h"
#include "bindings.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"

namespace cfear::python {

// A RadarPoint is four floats, so the point vector is the (N, 4) array as it stands.
static_assert(sizeof(RadarPoint) == 4 * sizeof(float), "RadarPoint must be 4 packed floats");

py::array_t<float> pointsToArray(RadarPoints&& points) {
  auto* owned = new RadarPoints(std::move(points));
  py::capsule owner(owned, [](void* p) { delete static_cast<RadarPoints*>(p); });
  const auto n = static_cast<py::ssize_t>(owned->size());
  return py::array_t<float>({n, py::ssize_t{4}}, reinterpret_cast<const float*>(owned->data()),
                            owner);
}

Printed<ArrayDict> featuresToDict(const std::vector<SurfaceFeature>& features) {
  const auto n = static_cast<py::ssize_t>(features.size());
  py::array_t<double> means({n, py::ssize_t{2}}), normals({n, py::ssize_t{2}}),
      covariances({n, py::ssize_t{2}, py::ssize_t{2}}), planarity(n), mean_intensity(n);
  py::array_t<std::int32_t> num_points(n);
  auto m = means.mutable_unchecked<2>();
  auto nr = normals.mutable_unchecked<2>();
  auto c = covariances.mutable_unchecked<3>();
  auto p = planarity.mutable_unchecked<1>();
  auto mi = mean_intensity.mutable_unchecked<1>();
  auto np_ = num_points.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const SurfaceFeature& f = features[static_cast<std::size_t>(i)];
    for (int d = 0; d < 2; ++d) {
      m(i, d) = f.mean(d);
      nr(i, d) = f.normal(d);
      for (int e = 0; e < 2; ++e) c(i, d, e) = f.covariance(d, e);
    }
    p(i) = f.planarity;
    mi(i) = f.mean_intensity;
    np_(i) = f.num_points;
  }
  py::dict out;
  out["means"] = means;
  out["normals"] = normals;
  out["covariances"] = covariances;
  out["num_points"] = num_points;
  out["planarity"] = planarity;
  out["mean_intensity"] = mean_intensity;
  return Printed<ArrayDict>(std::move(out));
}

std::vector<SurfaceFeature> featuresFromDict(const py::handle& object, const std::string& what) {
  if (!py::isinstance<py::dict>(object))
    throw py::type_error(what + ": expected a dict of arrays as surface_features returns");
  const auto dict = py::reinterpret_borrow<py::dict>(object);
  const auto field = [&](const char* key, int ndim) {
    if (!dict.contains(key)) throw py::value_error(what + ": no '" + key + "' array");
    return checkedArray<double>(dict[key], what + "['" + key + "']", ndim);
  };
  const auto means = field("means", 2), normals = field("normals", 2),
             covariances = field("covariances", 3);
  const py::ssize_t n = means.shape(0);
  if (means.shape(1) != 2 || normals.shape(0) != n || normals.shape(1) != 2 ||
      covariances.shape(0) != n || covariances.shape(1) != 2 || covariances.shape(2) != 2)
    throw py::value_error(what +
                          ": expected means (M, 2), normals (M, 2), covariances (M, 2, 2)"
                          ", got " +
                          shapeText(means) + ", " + shapeText(normals) + ", " +
                          shapeText(covariances));
  std::vector<SurfaceFeature> features(static_cast<std::size_t>(n));
  const auto m = means.unchecked<2>();
  const auto nr = normals.unchecked<2>();
  const auto c = covariances.unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i) {
    auto& f = features[static_cast<std::size_t>(i)];
    f.mean = {m(i, 0), m(i, 1)};
    f.normal = {nr(i, 0), nr(i, 1)};
    f.covariance << c(i, 0, 0), c(i, 0, 1), c(i, 1, 0), c(i, 1, 1);
    // A NaN normal or covariance would register to a plausible "converged" pose.
    if (!f.mean.allFinite() || !f.normal.allFinite() || !f.covariance.allFinite())
      throw py::value_error(what + ": surface point " + std::to_string(i) +
                            " has a NaN or infinite mean, normal or covariance");
  }
  if (dict.contains("planarity")) {
    const auto p = checkedArray<double>(dict["planarity"], what + "['planarity']", 1);
    if (p.shape(0) != n) throw py::value_error(what + "['planarity']: one value per feature");
    for (py::ssize_t i = 0; i < n; ++i) features[static_cast<std::size_t>(i)].planarity = p.at(i);
  }
  if (dict.contains("num_points")) {
    const auto k = checkedArray<std::int32_t>(dict["num_points"], what + "['num_points']", 1);
    if (k.shape(0) != n) throw py::value_error(what + "['num_points']: one value per feature");
    for (py::ssize_t i = 0; i < n; ++i) features[static_cast<std::size_t>(i)].num_points = k.at(i);
  }
  if (dict.contains("mean_intensity")) {
    const auto v = checkedArray<double>(dict["mean_intensity"], what + "['mean_intensity']", 1);
    if (v.shape(0) != n) throw py::value_error(what + "['mean_intensity']: one value per feature");
    for (py::ssize_t i = 0; i < n; ++i)
      features[static_cast<std::size_t>(i)].mean_intensity = v.at(i);
  }
  return features;
}

namespace {

// (N, 3) or (N, 4) float32/float64 points: x, y, intensity (time offset, if any, unused).
RadarPoints pointsFromArray(const py::handle& object) {
  checkArrayObject(object, "points");
  const auto any = py::reinterpret_borrow<py::array>(object);
  if (!py::isinstance<py::array_t<float>>(any) && !py::isinstance<py::array_t<double>>(any))
    throwWrongDtype(any, "points", "float32 or float64");
  checkLayout(any, "points", 2);
  if (any.shape(1) != 3 && any.shape(1) != 4)
    throw py::value_error("points: shape " + shapeText(any) +
                          ", expected (N, 3) or (N, 4): x, y, intensity[, time offset]");
  const auto values = py::array_t<double, py::array::forcecast>::ensure(any);
  const auto in = values.unchecked<2>();
  RadarPoints points(static_cast<std::size_t>(in.shape(0)));
  for (py::ssize_t i = 0; i < in.shape(0); ++i) {
    auto& pt = points[static_cast<std::size_t>(i)];
    pt.x_m = static_cast<float>(in(i, 0));
    pt.y_m = static_cast<float>(in(i, 1));
    pt.intensity = static_cast<float>(in(i, 2));
    pt.time_offset_s = in.shape(1) > 3 ? static_cast<float>(in(i, 3)) : 0.0f;
  }
  return points;
}

}  // namespace

void bindFeatures(py::module_& m) {
  const KStrongestParams filter;
  m.def(
      "k_strongest_points",
      [](const PolarScan& scan, int k, double z_min, double min_distance_m) {
        if (k < 1) throw py::value_error("k must be at least 1, got " + std::to_string(k));
        const KStrongestParams params{k, z_min, min_distance_m};
        RadarPoints points;
        {
          py::gil_scoped_release nogil;
          kStrongestPoints(scan, params, points);
        }
        return pointsToArray(std::move(points));
      },
      py::arg("scan"), py::arg("k") = filter.k, py::arg("z_min") = filter.z_min,
      py::arg("min_distance_m") = filter.min_distance_m,
      "CFEAR's k-strongest filter: per azimuth the k strongest bins of intensity >= z_min at "
      "range >= min_distance_m, as float32 (N, 4): x, y (m, sensor frame), intensity, time "
      "offset from mid-sweep (s). No motion compensation. Raises ValueError for k < 1, "
      "cfear.Error for k over 4096, z_min outside [0, 255] or min_distance_m outside "
      "[0, 1000] m.");

  const SurfaceFeatureParams features;
  m.def(
      "surface_features",
      [](const Printed<Float32Or64Array>& points_object, double grid_resolution_m,
         int min_points_per_cell, bool intensity_weighting, double intensity_offset,
         double max_condition, double min_eigen_product) {
        if (!(grid_resolution_m > 0)) throw py::value_error("grid_resolution_m must be positive");
        const RadarPoints points = pointsFromArray(points_object);
        // Weighted by intensity, points no stronger than the offset weigh nothing: all of
        // them so is an input mistake (no intensity column filled), not an empty scene.
        bool any_weight = !intensity_weighting || points.empty();
        for (const RadarPoint& p : points)
          any_weight = any_weight || p.intensity > intensity_offset;
        if (!any_weight)
          throw py::value_error(
              "points: every intensity (column 2) is at most intensity_offset (" +
              std::to_string(intensity_offset) +
              "), so with intensity_weighting every point weighs 0 and no surface point can be "
              "made; give the intensities (0-255) or intensity_weighting=False");
        SurfaceFeatureParams params;
        params.grid_resolution_m = grid_resolution_m;
        params.min_points_per_cell = min_points_per_cell;
        params.intensity_weighting = intensity_weighting;
        params.intensity_offset = intensity_offset;
        params.max_condition = max_condition;
        params.min_eigen_product = min_eigen_product;
        std::vector<SurfaceFeature> found;
        {
          py::gil_scoped_release nogil;
          found = gridSurfaceFeatures(points, params);
        }
        return featuresToDict(found);
      },
      py::arg("points"), py::arg("grid_resolution_m") = features.grid_resolution_m,
      py::arg("min_points_per_cell") = features.min_points_per_cell,
      // noconvert: pybind11 would read None (or 0, 2.5, an array) as a bool by its truth.
      py::arg("intensity_weighting").noconvert() = features.intensity_weighting,
      py::arg("intensity_offset") = features.intensity_offset,
      py::arg("max_condition") = features.max_condition,
      py::arg("min_eigen_product") = features.min_eigen_product,
      "CFEAR's oriented surface points of points float32 or float64 (N, 3) or (N, 4) (x m, y m, "
      "intensity[, time offset s], as k_strongest_points returns them): a dict of float64 "
      "arrays 'means' (M, 2) m, 'normals' (M, 2), 'covariances' (M, 2, 2) m^2, 'num_points' "
      "(M,) int32, 'planarity' (M,), 'mean_intensity' (M,). A grid of grid_resolution_m (m) "
      "cells, each needing min_points_per_cell points; intensity_weighting weighs each point by "
      "max(intensity - intensity_offset, 0); a cell is kept while its covariance's condition is "
      "at most max_condition and its eigenvalues' product above min_eigen_product. Normals "
      "face the sensor at the origin. Raises TypeError or ValueError naming `points` for a "
      "wrong dtype or shape, ValueError when weighting leaves every point weightless, "
      "cfear.Error for a parameter outside the configuration's bounds.");
}

}  // namespace cfear::python
