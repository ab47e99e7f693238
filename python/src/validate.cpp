// lookahead.validate: an IPC plan checked against a problem (planner::validate, on the lifted
// task). A malformed plan raises ParseError; an inapplicable one is a result, not an error.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "problem.hpp"

namespace py = pybind11;

namespace lookahead::python {

namespace {

planner::ValidationResult validate(const Problem& problem, const std::string& plan_text,
                                   const std::string& plan_name) {
  const auto steps = translate_errors(InputErrorKind::Parse, {{plan_name, plan_text}},
                                      [&] { return planner::parse_ipc_plan(plan_text, plan_name); });
  return translate_errors(InputErrorKind::Unsupported, problem.sources,
                          [&] { return planner::validate(problem.planning, steps); });
}

}  // namespace

void bind_validate(py::module_& module) {
  py::class_<planner::ValidationResult>(module, "Validation", "Whether a plan solves a problem.")
      .def_readonly("valid", &planner::ValidationResult::valid)
      .def_readonly("failed_step", &planner::ValidationResult::failed_step,
                    "0-based index of the first inapplicable step, or None")
      .def_readonly("message", &planner::ValidationResult::message)
      .def_readonly("unmet_goals", &planner::ValidationResult::unmet_goals)
      .def_readonly("cost", &planner::ValidationResult::cost)
      .def("__bool__", [](const planner::ValidationResult& v) { return v.valid; })
      .def("__repr__", [](const planner::ValidationResult& v) {
        return v.valid ? std::string("<lookahead.Validation valid, cost ") + std::to_string(v.cost) + ">"
                       : "<lookahead.Validation invalid: " + v.message + ">";
      });
  module.def("_validate", &validate, py::arg("problem"), py::arg("plan_text"),
             py::arg("plan_name") = "<plan>", "Checks an IPC plan text against `problem`.");
}

}  // namespace lookahead::python
