#pragma once
// The Python-side holders of a parsed domain and of a planning problem. Both keep the source
// texts they were parsed from (for strings) so that later errors can show the offending line.

#include <string>
#include <vector>

#include "errors.hpp"
#include "lookahead/grammar/ast.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::python {

struct Domain {
  grammar::ast::Domain ast;
  std::vector<grammar::Diagnostic> warnings;
  SourceTexts sources;
};

struct Problem {
  planner::PlanningProblem planning;
  SourceTexts sources;
};

}  // namespace lookahead::python
