#pragma once
// Arguments the bindings check themselves, spelled in the signatures help() shows as the
// type they must be. An argument declared py::handle would print as `handle`; one declared
// py::array_t<T> would print well but pybind11 would convert it first (forcecast, or NumPy's
// safe casts without it: a uint8 array or a list becomes float64, a copy) or, with
// noconvert(), refuse it with its own multi-line message before arrays.h can say what is wrong
// ("intensity: dtype float64, expected uint8"). A Printed<S> takes any object, as a
// py::handle does, and pybind11 prints it as S::name; returned (a dict of arrays), it is
// the object it holds, printed so.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace cfear::python {

namespace py = pybind11;

inline bool anyObject(PyObject*) { return true; }  // the binding's own check comes later

template <typename Spelling>
class Printed : public py::object {
 public:
  PYBIND11_OBJECT_DEFAULT(Printed, py::object, anyObject)
};

// The spellings, as pybind11 prints its own types (py::array_t, std::optional, std::map).
template <typename T>
struct ArrayOf {  // numpy.ndarray[numpy.float64]
  static constexpr auto name = py::detail::handle_type_name<py::array_t<T>>::name;
};
template <typename S>
struct OptionalOf {  // Optional[...]: None is allowed
  static constexpr auto name =
      py::detail::const_name("Optional[") + S::name + py::detail::const_name("]");
};
struct Float32Or64Array {
  static constexpr auto name = py::detail::const_name("Union[") + ArrayOf<float>::name +
                               py::detail::const_name(", ") + ArrayOf<double>::name +
                               py::detail::const_name("]");
};
struct ArrayDict {  // surface points, as surface_features returns them
  static constexpr auto name = py::detail::const_name("Dict[str, numpy.ndarray]");
};
struct OptionalInt {
  static constexpr auto name = py::detail::const_name("Optional[int]");
};

template <typename T>
using ArrayArg = Printed<ArrayOf<T>>;
template <typename T>
using OptionalArrayArg = Printed<OptionalOf<ArrayOf<T>>>;

}  // namespace cfear::python

namespace pybind11::detail {
template <typename Spelling>
struct handle_type_name<cfear::python::Printed<Spelling>> {
  static constexpr auto name = Spelling::name;
};
}  // namespace pybind11::detail
