#pragma once
// Writes an AST back as PDDL text that parses to an equal AST.
//
// Exceptions: to_pddl() throws nothing but std::bad_alloc.

#include <string>

#include "lookahead/grammar/ast.hpp"

namespace lookahead::grammar {

std::string to_pddl(const ast::Domain& domain);
std::string to_pddl(const ast::Problem& problem);

}  // namespace lookahead::grammar
