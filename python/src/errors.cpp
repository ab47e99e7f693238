// Python exception classes and the translation of C++ errors into them (see errors.hpp).

#include "errors.hpp"

#include <Python.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "lookahead/support/input_file.hpp"

namespace py = pybind11;

namespace lookahead::python {

InputError::InputError(InputErrorKind kind, std::vector<grammar::Diagnostic> diagnostics,
                       std::string message)
    : std::runtime_error(std::move(message)), kind_(kind), diagnostics_(std::move(diagnostics)) {}

namespace {

std::string strip_newline(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::string source_of(const std::string& file, const SourceTexts& sources) {
  if (const auto it = sources.find(file); it != sources.end()) return it->second;
  if (file.empty() || file.front() == '<') return {};
  try {
    return support::read_input_file(file);
  } catch (const std::exception&) {
    return {};  // the message then has no source line, only the location
  }
}

// Exception classes live as long as the interpreter (module attributes hold them too).
struct ExceptionClasses {
  PyObject* error = nullptr;
  PyObject* input_error = nullptr;
  PyObject* parse_error = nullptr;
  PyObject* unsupported_error = nullptr;
  PyObject* file_error = nullptr;
};
ExceptionClasses classes;

PyObject* new_class(py::module_& module, const char* name, const char* doc, py::tuple bases) {
  const std::string qualified = "lookahead." + std::string(name);
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  module.add_object(name, py::handle(type));  // the module keeps a reference, so do we
  Py_INCREF(type);
  return type;
}

void raise(PyObject* type, const std::string& message, const char* attribute, py::object value) {
  py::object instance = py::reinterpret_steal<py::object>(
      PyObject_CallFunction(type, "s", message.c_str()));
  if (!instance) throw py::error_already_set();
  instance.attr(attribute) = std::move(value);
  PyErr_SetObject(type, instance.ptr());
}

void translate(std::exception_ptr pending) {
  try {
    if (pending) std::rethrow_exception(pending);
  } catch (const InputError& error) {
    PyObject* type = error.kind() == InputErrorKind::Unsupported ? classes.unsupported_error
                                                                 : classes.parse_error;
    raise(type, error.what(), "diagnostics", py::cast(error.diagnostics()));
  } catch (const grammar::ParseError& error) {
    raise(classes.parse_error, render_first_error(error, {}), "diagnostics",
          py::cast(error.diagnostics()));
  } catch (const support::InputFileError& error) {
    raise(classes.file_error, error.what(), "filename", py::str(error.path()));
  }
}

void bind_diagnostic(py::module_& module) {
  py::class_<grammar::Diagnostic>(module, "Diagnostic",
                                  "One located error or warning in PDDL input.")
      .def_property_readonly("file", [](const grammar::Diagnostic& d) { return d.location.file; })
      .def_property_readonly("line", [](const grammar::Diagnostic& d) { return d.location.line; },
                             "1-based; 0 when unknown")
      .def_property_readonly("column",
                             [](const grammar::Diagnostic& d) { return d.location.column; })
      .def_readonly("message", &grammar::Diagnostic::message)
      .def_property_readonly("severity",
                             [](const grammar::Diagnostic& d) {
                               return d.severity == grammar::Severity::Error ? "error" : "warning";
                             })
      .def("__str__", [](const grammar::Diagnostic& d) { return strip_newline(render(d, {})); })
      .def("__repr__", [](const grammar::Diagnostic& d) {
        return "<Diagnostic " + strip_newline(render(d, {})) + ">";
      });
}

}  // namespace

std::string render_first_error(const grammar::ParseError& error, const SourceTexts& sources) {
  const grammar::Diagnostic& first = error.first();
  std::string message = strip_newline(render(first, source_of(first.location.file, sources)));
  std::size_t more = 0;
  for (const auto& d : error.diagnostics()) {
    if (d.severity == grammar::Severity::Error && &d != &first) ++more;
  }
  if (more > 0) {
    message += "\n(and " + std::to_string(more) + (more == 1 ? " more error)" : " more errors)");
  }
  return message;
}

void bind_errors(py::module_& module) {
  bind_diagnostic(module);
  classes.error = new_class(module, "Error", "Base of the errors lookahead raises on bad input.",
                            py::make_tuple(py::handle(PyExc_Exception)));
  classes.input_error = new_class(
      module, "InputError", "A located problem in PDDL input; .diagnostics lists them all.",
      py::make_tuple(py::handle(classes.error), py::handle(PyExc_ValueError)));
  classes.parse_error = new_class(
      module, "ParseError",
      "Syntax or semantic error while loading or building a problem, or a malformed plan.",
      py::make_tuple(py::handle(classes.input_error)));
  classes.unsupported_error =
      new_class(module, "UnsupportedError",
                "A PDDL construct outside the supported fragment, found when translating.",
                py::make_tuple(py::handle(classes.input_error)));
  classes.file_error = new_class(
      module, "FileError", "An input file that cannot be read (.filename names it).",
      py::make_tuple(py::handle(classes.error), py::handle(PyExc_OSError)));
  // OSError's own __str__ would print "[Errno None] None: 'path'"; the message says it all.
  py::handle(classes.file_error)
      .attr("__str__") = py::cpp_function(
      [](py::handle self) { return py::str(self.attr("args")[py::int_(0)]); },
      py::name("__str__"), py::is_method(py::handle(classes.file_error)));
  py::register_exception_translator(&translate);
}

}  // namespace lookahead::python
