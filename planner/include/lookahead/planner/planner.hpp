#pragma once
// The embedding API: from PDDL (files, strings, or a problem built in code over a parsed
// domain) to a plan with statistics, in-process.
//
//   auto problem = lookahead::planner::load_files("domain.pddl", "p01.pddl");
//   lookahead::planner::SolveOptions options;            // lazy GBF + FF + preferred ops
//   auto result = lookahead::planner::solve(problem, options);
//   if (result.status == SearchStatus::Solved) std::cout << to_ipc_plan(result.plan);
//
// Errors in the input (syntax, semantics, unsupported constructs) are thrown as
// grammar::ParseError carrying located diagnostics.
//
// Exceptions: load_files, load_strings, make_problem, ground and parse_ipc_plan throw
//  grammar::ParseError (located; an unreadable file is one at line 0). solve(const
//  PlanningProblem&) throws grammar::ParseError for constructs outside the supported fragment;
//  both solve() overloads report exhausted memory as SearchStatus::OutOfMemory and throw
//  std::length_error or std::overflow_error for tasks beyond the search's id and cost ranges
//  (search.hpp). validate() throws grammar::ParseError when the problem cannot be translated;
//  an invalid plan is a result, not an exception. to_ipc_plan() throws nothing but
//  std::bad_alloc.

#include <optional>
#include <string>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/grammar/parser.hpp"
#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::planner {

// A parsed and checked domain and problem, with the source texts kept for error rendering.
struct PlanningProblem {
  grammar::ast::Domain domain;
  grammar::ast::Problem problem;
  std::vector<grammar::Diagnostic> warnings;
  double parse_seconds = 0.0;
};

PlanningProblem load_files(const std::string& domain_path, const std::string& problem_path,
                           const grammar::ParseOptions& options = {});
PlanningProblem load_strings(const std::string& domain_text, const std::string& problem_text,
                             const grammar::ParseOptions& options = {});

// A problem built in code over a parsed domain: objects with their types, true init atoms,
// and a conjunctive goal of atoms (`negated` for a goal that the atom be false).
struct ObjectSpec {
  std::string name;
  std::string type;  // "object" when untyped
};
struct AtomSpec {
  std::string predicate;
  std::vector<std::string> arguments;
  bool negated = false;  // goals only
};
// Names are lower-cased. When the domain declares (total-cost), the problem gets
// (= (total-cost) 0) and (:metric minimize (total-cost)) as its own files would. Throws
// grammar::ParseError when grammar::check_problem finds errors (undefined names, arity,
// types); its warnings are kept in PlanningProblem::warnings.
PlanningProblem make_problem(const grammar::ast::Domain& domain, const std::string& name,
                             const std::vector<ObjectSpec>& objects,
                             const std::vector<AtomSpec>& init, const std::vector<AtomSpec>& goal);

struct GroundingStatistics {
  std::size_t lifted_actions = 0;
  std::size_t reachable_atoms = 0;    // before removing static facts
  std::size_t fluent_facts = 0;
  std::size_t operators = 0;
  bool goal_relaxed_reachable = true;  // false: unsolvable without search
  double translate_seconds = 0.0;
  double ground_seconds = 0.0;
};

// Translation to the lifted task and grounding by relaxed reachability. Throws
// grammar::ParseError ("not supported: ...") for constructs outside the supported fragment.
// When the goal is unreachable in the delete relaxation (statistics->goal_relaxed_reachable
// is false) the returned task is a trivially dead one: no operators and a goal fact nothing
// adds, so that no search can mistake it for the original task. See lifted_task.hpp for the
// two steps separately (translate, then ground a LiftedTask).
GroundTask ground(const PlanningProblem& problem, GroundingStatistics* statistics = nullptr);

struct PlanStep {
  std::string action;                  // lower case schema name
  std::vector<std::string> arguments;  // lower case object names
  bool operator==(const PlanStep&) const = default;
};

struct Plan {
  std::vector<PlanStep> steps;
  Cost cost = 0;
  bool unit_cost = true;
};

// The plan in IPC format: one "(action arg ...)" per line, then "; cost = N (unit cost)" or
// "; cost = N (general cost)".
std::string to_ipc_plan(const Plan& plan);
// Reads an IPC plan (comments and blank lines skipped); throws ParseError on bad syntax.
std::vector<PlanStep> parse_ipc_plan(const std::string& text, const std::string& file);

// For solve(const PlanningProblem&) the search time limit covers grounding too: the search
// gets what is left of it after grounding (OutOfTime without searching when nothing is).
struct SolveOptions {
  SearchOptions search;
};

struct SolveResult {
  SearchStatus status = SearchStatus::Unsolvable;
  Plan plan;
  SearchStatistics search_statistics;
  GroundingStatistics grounding_statistics;
  std::size_t facts = 0;
  std::size_t operators = 0;
  double parse_seconds = 0.0;
  double total_seconds = 0.0;
};

SolveResult solve(const PlanningProblem& problem, const SolveOptions& options = {});
// Solve an already grounded task (the executor replans on one domain many times).
SolveResult solve(const GroundTask& task, const SolveOptions& options = {});

// Plan validation on the lifted task (independent of grounding): applies the steps in order.
struct ValidationResult {
  bool valid = false;
  std::optional<std::size_t> failed_step;  // 0-based index of the first inapplicable step
  std::string message;                      // e.g. "step 3 (move a b): precondition (at a) is false"
                                            // (steps counted from 1 in messages, as in the file)
  std::vector<std::string> unmet_goals;     // when all steps applied but the goal does not hold
  Cost cost = 0;
};
ValidationResult validate(const PlanningProblem& problem, const std::vector<PlanStep>& plan);

}  // namespace lookahead::planner
