// The `lookahead._lookahead` extension module. lookahead/__init__.py is its Python face.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "lookahead/support/version.hpp"

PYBIND11_MODULE(_lookahead, module) {
  module.doc() = "Lookahead's PDDL planner, in-process (the C++ planner library).";
  module.attr("__version__") = lookahead::support::project_version();
  module.attr("git_revision") = lookahead::support::git_revision();
  lookahead::python::bind_errors(module);
  lookahead::python::bind_problem(module);
  lookahead::python::bind_solve(module);
  lookahead::python::bind_validate(module);
}
