// The problems of pddl/adl with their known optimal lengths, and how the end-to-end tests of
// those domains load and solve them.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "lookahead/planner/planner.hpp"

namespace lookahead::planner::adl_test {

struct Problem {
  std::string domain, problem;
  std::size_t optimal_length;  // by hand, and by breadth-first search
};

inline PlanningProblem load(const Problem& p) {
  const std::filesystem::path adl = std::filesystem::path(LOOKAHEAD_SOURCE_DIR) / "pddl" / "adl";
  return load_files((adl / p.domain / "domain.pddl").string(),
                    (adl / p.domain / (p.problem + ".pddl")).string());
}

inline SolveResult solve_with(const PlanningProblem& problem, SearchAlgorithm algorithm,
                              HeuristicKind heuristic, bool preferred) {
  SolveOptions options;
  options.search.algorithm = algorithm;
  options.search.heuristic = heuristic;
  options.search.preferred_operators = preferred;
  return solve(problem, options);
}

}  // namespace lookahead::planner::adl_test
