// The problems of pddl/adl with their known optimal lengths, and how the end-to-end tests of
// those domains load and solve them.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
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

// LAMA's named configurations solve `p` with landmarks, unreplaced, and the plans are valid.
inline void expect_lama_solves(const Problem& p) {
  SCOPED_TRACE(p.domain + " " + p.problem);
  const PlanningProblem problem = load(p);
  for (const char* alias : {"lama-first", "lama"}) {
    SolveOptions options;
    options.search = *named_configuration(alias);
    options.search.time_limit = std::chrono::seconds(10);
    const SolveResult result = solve(problem, options);
    ASSERT_EQ(result.status, SearchStatus::Solved) << alias;
    const ValidationResult valid = validate(problem, result.plan.steps);
    EXPECT_TRUE(valid.valid) << alias << ": " << valid.message;
    EXPECT_GT(result.search_statistics.landmarks, 0u) << alias;
    EXPECT_TRUE(result.configuration_note.empty()) << result.configuration_note;
    EXPECT_GE(result.plan.steps.size(), p.optimal_length) << alias;
  }
}

}  // namespace lookahead::planner::adl_test
