#pragma once
// Parsing and checking PDDL domains and problems.
//
//   auto domain = lookahead::grammar::parse_domain_file("domain.pddl");
//   auto problem = lookahead::grammar::parse_problem_file("p01.pddl", domain.domain);
//
// Both throw ParseError (with located diagnostics) on syntax or semantic errors; warnings
// (e.g. a requirement used but not declared) come back in the result, or are errors when
// `strict` is set.
//
// Exceptions: parse_domain*, parse_problem* throw ParseError (syntax and semantic errors,
//  located; a file that cannot be read is a ParseError at line 0); check_domain and
//  check_problem return their diagnostics and throw nothing but std::bad_alloc.

#include <string>
#include <string_view>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"

namespace lookahead::grammar {

struct ParseOptions {
  bool strict = false;  // undeclared requirements become errors instead of warnings
};

struct ParsedDomain {
  ast::Domain domain;
  std::vector<Diagnostic> warnings;
};

struct ParsedProblem {
  ast::Problem problem;
  std::vector<Diagnostic> warnings;
};

// Syntax only: text to AST, no semantic checks. `file` labels locations.
ast::Domain parse_domain_syntax(std::string_view text, const std::string& file);
ast::Problem parse_problem_syntax(std::string_view text, const std::string& file);

// Syntax plus semantic checks (undefined types, predicates, constants, variables; arity;
// duplicates; requirements).
ParsedDomain parse_domain(std::string_view text, const std::string& file,
                          const ParseOptions& options = {});
// The problem is checked against `domain` (objects and constants, predicate arity, types,
// the domain name it names).
ParsedProblem parse_problem(std::string_view text, const std::string& file,
                            const ast::Domain& domain, const ParseOptions& options = {});

// Read the file (through support::read_input_file: regular files only, size cap) and parse
// it; a file that cannot be read is a ParseError of kind Unreadable (Limit when over the cap)
// at line 0.
// The guarded read alone (for callers that keep the text, e.g. for caret lines).
std::string read_source_file(const std::string& path);
ParsedDomain parse_domain_file(const std::string& path, const ParseOptions& options = {});
ParsedProblem parse_problem_file(const std::string& path, const ast::Domain& domain,
                                 const ParseOptions& options = {});

// Semantic checks on an AST built or modified in code; returns the diagnostics found.
std::vector<Diagnostic> check_domain(const ast::Domain& domain, const ParseOptions& options = {});
std::vector<Diagnostic> check_problem(const ast::Problem& problem, const ast::Domain& domain,
                                      const ParseOptions& options = {});

}  // namespace lookahead::grammar
