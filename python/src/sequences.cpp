// cfear.open_dataset and cfear.simulate: a dataset folder or a simulated drive as a Python
// sequence of PolarScan, read lazily (decoding a scan releases the GIL), with its ground truth.
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "arrays.h"
#include "bindings.h"
#include "cfear/error.h"
#include "cfear/run/input_spec.h"
#include "cfear/sim/simulated_sequence.h"
#include "cfear/sim/world.h"

namespace cfear::python {

namespace {

// What openInput opened, shared so that iterators outlive nothing they read from.
struct Sequence {
  std::string label, description;
  std::shared_ptr<const ScanSequence> scans;

  std::size_t index(py::ssize_t i) const {
    const auto n = static_cast<py::ssize_t>(scans->size());
    const py::ssize_t asked = i;  // the message names the index the caller gave
    if (i < 0) i += n;
    if (i < 0 || i >= n)
      throw py::index_error("scan index " + std::to_string(asked) + " out of range for " +
                            std::to_string(n) + " scans");
    return static_cast<std::size_t>(i);
  }
  PolarScan read(std::size_t i) const {
    py::gil_scoped_release nogil;
    return scans->read(i);
  }
};

Sequence sequenceOf(OpenedInput input) {
  return {input.label, input.description, std::move(input.sequence)};
}

struct SequenceIterator {
  Sequence sequence;
  std::size_t next = 0;
};

}  // namespace

void bindSequences(py::module_& m) {
  // Registered before Sequence: a signature names a class by its Python name only if the class
  // is known when the method is defined (else its C++ name shows in help(Sequence.__iter__)).
  py::class_<SequenceIterator>(m, "SequenceIterator",
                               "iter(sequence): its scans from the first, each decoded when "
                               "next() reaches it (the GIL released meanwhile). Made by "
                               "Sequence.__iter__, not directly.")
      .def(
          "__iter__", [](SequenceIterator& it) -> SequenceIterator& { return it; },
          "the iterator itself")
      .def(
          "__next__",
          [](SequenceIterator& it) {
            if (it.next >= it.sequence.scans->size()) throw py::stop_iteration();
            return it.sequence.read(it.next++);
          },
          "the next scan as a PolarScan; raises StopIteration after the last, cfear.Error "
          "naming the file for a scan that cannot be decoded");

  py::class_<Sequence>(m, "Sequence",
                       "The scans of a dataset folder or a simulated drive, read on demand: "
                       "len(), [i] (negative from the end), iteration; each item a PolarScan.")
      .def(
          "__len__", [](const Sequence& s) { return s.scans->size(); }, "the number of scans")
      .def(
          "__getitem__", [](const Sequence& s, py::ssize_t i) { return s.read(s.index(i)); },
          py::arg("index"),
          "scan `index` (negative: from the end), decoded now, as a PolarScan; raises "
          "IndexError outside the sequence, cfear.Error naming the file for a scan that cannot "
          "be decoded")
      .def(
          "__iter__", [](const Sequence& s) { return SequenceIterator{s}; },
          "a SequenceIterator over the scans, from the first")
      .def_readonly("name", &Sequence::label,
                    "the name results are filed under (the folder's name, sim_urban_200m, ...)")
      .def_readonly("description", &Sequence::description,
                    "what the input is, e.g. 'real oxford scans', 'simulated urban drive'")
      .def_property_readonly(
          "kind", [](const Sequence& s) { return datasetKindName(s.scans->kind()); },
          "'oxford', 'boreas', 'mulran' or 'radiate' (a simulated drive reads as oxford)")
      .def_property_readonly(
          "folder", [](const Sequence& s) { return s.scans->folder(); },
          "the dataset folder ('simulated:SCENE' for a simulated drive)")
      .def_property_readonly(
          "scan_names",
          [](const Sequence& s) {
            std::vector<std::string> names;
            for (std::size_t i = 0; i < s.scans->size(); ++i)
              names.push_back(s.scans->entry(i).name);
            return names;
          },
          "each scan's file stem: the dataset's own stamp")
      .def_property_readonly(
          "scan_stamps_us",
          [](const Sequence& s) {
            py::array_t<std::int64_t> stamps(static_cast<py::ssize_t>(s.scans->size()));
            auto out = stamps.mutable_unchecked<1>();
            for (std::size_t i = 0; i < s.scans->size(); ++i)
              out(static_cast<py::ssize_t>(i)) = s.scans->entry(i).name_stamp_us;
            return stamps;
          },
          "int64 (N,), each scan's file stamp in us: what the Boreas benchmark format names scans "
          "by (Oxford: first azimuth, Boreas: azimuth 199, MulRan: last azimuth)")
      .def_property_readonly(
          "scan_paths",
          [](const Sequence& s) {
            std::vector<std::string> paths;
            for (std::size_t i = 0; i < s.scans->size(); ++i)
              paths.push_back(s.scans->entry(i).path);
            return paths;
          },
          "each scan's image file (a .png; '' for a simulated scan)")
      .def_property_readonly(
          "has_ground_truth", [](const Sequence& s) { return s.scans->groundTruth().has_value(); },
          "whether ground_truth holds poses (False if there was none, or load_ground_truth=False)")
      .def_property_readonly(
          "ground_truth",
          [](const Sequence& s) -> std::optional<py::array_t<double>> {
            if (!s.scans->groundTruth()) return std::nullopt;
            return posesToArray(*s.scans->groundTruth());
          },
          "float64 (N, 4, 4), one pose per scan relative to the first (T_first_scan), or None")
      .def_property_readonly(
          "ground_truth_timestamps_us",
          [](const Sequence& s) -> std::optional<py::array_t<std::int64_t>> {
            if (!s.scans->groundTruth()) return std::nullopt;
            return timestampsToArray(*s.scans->groundTruth());
          },
          "int64 (N,), the scan timestamps (mid-sweep, us) of the ground-truth poses, or None")
      .def_property_readonly(
          "ground_truth_path", [](const Sequence& s) { return s.scans->groundTruthPath(); },
          "the file the ground truth was read from ('' if none; 'simulator' when simulated)")
      .def(
          "__repr__",
          [](const Sequence& s) {
            return "<cfear.Sequence " + s.label + ": " + std::to_string(s.scans->size()) +
                   " scans, " + s.description + ">";
          },
          "'<cfear.Sequence NAME: N scans, DESCRIPTION>'");

  m.def(
      "open_dataset",
      [](const std::string& path, const std::string& dataset, bool load_ground_truth,
         double range_resolution_m, const std::string& topic, const std::string& gt_topic) {
        SequenceOptions options;
        options.load_ground_truth = load_ground_truth;
        options.range_resolution_m = range_resolution_m;
        InputSpec spec = folderInput(path, datasetKindFromName(dataset), options);
        spec.bag.scan_topic = topic;
        spec.bag.gt_topic = gt_topic;
        py::gil_scoped_release nogil;  // listing a folder of thousands of scans
        return sequenceOf(openInput(spec));
      },
      // noconvert: pybind11 would read None, 0 or 2.5 as a bool (by its truth), not refuse it.
      py::arg("path"), py::arg("dataset") = "auto", py::kw_only(),
      py::arg("load_ground_truth").noconvert() = true, py::arg("range_resolution_m") = 0.0,
      py::arg("topic") = "/Navtech/Polar", py::arg("gt_topic") = "/gt",
      "A dataset folder or a ROS bag (.bag, .db3) as a Sequence, its scans read on demand. "
      "dataset: 'auto' (the layout detected as the tools do), 'oxford', 'boreas', 'mulran', "
      "'radiate' or 'bag'; topic and gt_topic: a bag's scan (sensor_msgs/Image) and "
      "ground-truth (nav_msgs/Odometry) topics; "
      "load_ground_truth=False ignores the ground-truth files; range_resolution_m > 0 "
      "replaces the dataset's metres per bin (0: the dataset's). Raises cfear.Error naming the "
      "folder or file for a missing folder, an unknown layout or a bad ground-truth file.");

  m.def(
      "simulate",
      [](const std::string& scene, double length_m, std::uint32_t seed, const std::string& sensor,
         std::size_t max_scans) {
        if (!(length_m > 0)) throw py::value_error("length_m must be positive");
        sim::SimulationParams params;
        params.scene = sim::sceneFromName(scene);
        params.length_m = length_m;
        params.seed = seed;
        params.sensor = sensor;
        params.max_scans = max_scans;
        py::gil_scoped_release nogil;
        return sequenceOf(openInput(simulatedInput(params)));
      },
      py::arg("scene") = "urban", py::arg("length_m") = 2000.0, py::arg("seed") = 7, py::kw_only(),
      py::arg("sensor") = "oxford", py::arg("max_scans") = 0,
      "A simulated drive as a Sequence: the scans of cfear_odometry --simulate SCENE --length-m "
      "L --seed S, rendered on demand, with the exact ground truth. scene: urban, suburban, "
      "highway, forest, corridor or motorway; length_m: the path length in m; sensor: "
      "'oxford', 'boreas', 'boreas-rt' or 'mulran'; max_scans: at most this many scans (0: "
      "the whole drive). Raises ValueError for length_m <= 0, cfear.Error for an unknown scene "
      "or sensor.");
}

}  // namespace cfear::python
