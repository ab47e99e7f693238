#pragma once
// The pieces of the `lookahead._lookahead` extension module, one per concept; module.cpp calls
// each in turn. Every piece binds only the planner's public API (planner.hpp, search.hpp).

#include <pybind11/pybind11.h>

namespace lookahead::python {

void bind_errors(pybind11::module_& module);    // exception classes and their translation
void bind_problem(pybind11::module_& module);   // Domain, Problem, loading, make_problem
void bind_solve(pybind11::module_& module);     // Result, solve
void bind_validate(pybind11::module_& module);  // Validation, validate

}  // namespace lookahead::python
