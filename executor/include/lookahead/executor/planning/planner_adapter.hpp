#pragma once
// The planner library behind the loop's TaskPlanner interface, in-process, no PDDL printed.
//
// The domain is parsed once. Each call builds the problem in code (planner::make_problem: the
// binding's objects, the estimated state as init, the goal) and runs the planner library's one
// solve pipeline (planner::solve) with the chosen algorithm and heuristic. The predicted state
// after every step comes from the ground operators' add and delete effects (fact ids, named
// through the task's symbol table, never parsed) applied to the estimated atoms, so facts that
// grounding dropped as static or always true keep their observed value.
//
// Cost: grounding dominates on small tasks; see benchmarks/results/executor.md.
//
// Exceptions: as each function says (grammar::ParseError, std::invalid_argument).

#include <string>

#include "lookahead/executor/core/task_planner.hpp"
#include "lookahead/grammar/ast.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::executor {

class LibraryPlanner : public TaskPlanner {
 public:
  // Throws grammar::ParseError when the domain file cannot be read or parsed.
  LibraryPlanner(const std::string& domain_path, planner::SearchOptions options = {});
  PlanningResult plan(const PlanningRequest& request) override;
  std::string describe() const override;
  const planner::SearchOptions& options() const { return options_; }

 private:
  grammar::ast::Domain domain_;
  planner::SearchOptions options_;
};

// Search options from command-line names ("lazy-gbf", "ff"); throws std::invalid_argument
// naming the unknown value. Empty names keep the default.
planner::SearchOptions search_options_from_names(const std::string& search,
                                                 const std::string& heuristic);

}  // namespace lookahead::executor
