// cfear._cfear: CFEAR radar odometry (cfear::core) for Python. The package cfear re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cfear/error.h"
#include "cfear/version.h"

namespace {

namespace py = pybind11;

// cfear.Error, a RuntimeError carrying the tools' message ("<file>: <problem>", what the tools
// print after "<tool>: error: ") and the file at fault in `.where`. Created once per process
// and never freed: the translator below may run until the interpreter exits.
py::handle g_error_type;

void translateError(std::exception_ptr thrown) {
  try {
    if (thrown) std::rethrow_exception(thrown);
  } catch (const cfear::Error& e) {
    py::gil_scoped_acquire gil;
    // A message quotes file content, which need not be UTF-8: the bytes that are not become
    // U+FFFD instead of a UnicodeDecodeError that loses the message and the file's name.
    const auto text = [](const std::string& s) {
      return py::reinterpret_steal<py::object>(
          PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace"));
    };
    py::object error = py::reinterpret_borrow<py::object>(g_error_type)(text(e.what()));
    error.attr("where") = text(e.where());
    PyErr_SetObject(g_error_type.ptr(), error.ptr());
  }
}

}  // namespace

PYBIND11_MODULE(_cfear, m) {
  m.doc() = "CFEAR radar odometry (cfear::core): numpy polar scans in, poses out.";
  m.attr("__version__") = CFEAR_VERSION_STRING;
  g_error_type = PyErr_NewExceptionWithDoc(
      "cfear.Error",
      "Bad input or a failed step, with the one-line message the command-line tools print: "
      "'<file>: <problem>'. `where` is the file or folder at fault ('' if none).",
      PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::reinterpret_borrow<py::object>(g_error_type);
  py::register_exception_translator(translateError);
  cfear::python::bindPolarScan(m);
  cfear::python::bindSequences(m);
  cfear::python::bindOdometry(m);
  cfear::python::bindFeatures(m);
  cfear::python::bindMetrics(m);
  cfear::python::bindRegistration(m);
}
