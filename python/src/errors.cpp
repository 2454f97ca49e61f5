#include "errors.h"

#include "envlight/core/error.h"

namespace envlight::python {

namespace py = pybind11;

namespace {

// The Python classes, looked up once at import. Held for the interpreter's lifetime (a
// static py::object would be released after the interpreter is gone).
PyObject* g_usage = nullptr;
PyObject* g_input = nullptr;
PyObject* g_runtime = nullptr;

}  // namespace

void registerErrors(py::module_& m) {
  const py::module_ errors = py::module_::import("envlight._errors");
  g_usage = errors.attr("UsageError").cast<py::object>().release().ptr();
  g_input = errors.attr("InputError").cast<py::object>().release().ptr();
  g_runtime = errors.attr("Error").cast<py::object>().release().ptr();
  m.attr("Error") = errors.attr("Error");
  m.attr("UsageError") = errors.attr("UsageError");
  m.attr("InputError") = errors.attr("InputError");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyObject* type = e.kind() == ErrorKind::Usage   ? g_usage
                       : e.kind() == ErrorKind::Input ? g_input
                                                      : g_runtime;
      const char* kind = e.kind() == ErrorKind::Usage   ? "usage"
                         : e.kind() == ErrorKind::Input ? "input"
                                                        : "runtime";
      const std::string message = (e.subject().empty() ? "" : e.subject() + ": ") + e.what();
      const py::object value = py::reinterpret_borrow<py::object>(type)(message, kind, e.subject());
      PyErr_SetObject(type, value.ptr());
    }
  });
}

}  // namespace envlight::python
