// The ADL domains of pddl/adl (briefcase, miconic, keys-doors; keys-doors p02 has a
// disjunctive goal): every problem solved by the
// default configuration and by A* with hmax, every plan valid, optimal lengths checked
// against breadth-first search and the known values; LM-cut refused as unsupported unless it
// was only implied (then hmax replaces it); LAMA's searches, named, solve them all, an implied
// lama-first giving way to lazy greedy search.

#include <gtest/gtest.h>

#include <string>

#include "adl_problems.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

using adl_test::load;
using adl_test::Problem;
using adl_test::solve_with;

const Problem kAdlProblems[] = {
    {"briefcase", "p01", 8}, {"briefcase", "p02", 9},  {"miconic", "p01", 8},
    {"miconic", "p02", 9},   {"keys-doors", "p01", 8}, {"keys-doors", "p02", 5},
};

TEST(AdlDomains, EveryConfigurationSolvesWithValidPlans) {
  for (const Problem& p : kAdlProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    for (auto [algorithm, heuristic, preferred] :
         {std::tuple{SearchAlgorithm::LazyGreedy, HeuristicKind::FF, true},
          std::tuple{SearchAlgorithm::EagerGreedy, HeuristicKind::HAdd, false},
          std::tuple{SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::FF, false},
          std::tuple{SearchAlgorithm::LazyGreedy, HeuristicKind::GoalCount, false}}) {
      const SolveResult result = solve_with(problem, algorithm, heuristic, preferred);
      ASSERT_EQ(result.status, SearchStatus::Solved) << to_string(algorithm);
      const ValidationResult valid = validate(problem, result.plan.steps);
      EXPECT_TRUE(valid.valid) << valid.message;
      EXPECT_GE(result.plan.steps.size(), p.optimal_length);
    }
  }
}

TEST(AdlDomains, OptimalSearchesAgreeOnTheKnownLengths) {
  for (const Problem& p : kAdlProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    for (auto [algorithm, heuristic] : {std::pair{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind},
                                        std::pair{SearchAlgorithm::AStar, HeuristicKind::HMax},
                                        std::pair{SearchAlgorithm::AStar, HeuristicKind::Blind}}) {
      const SolveResult result = solve_with(problem, algorithm, heuristic, false);
      ASSERT_EQ(result.status, SearchStatus::Solved);
      EXPECT_EQ(result.plan.steps.size(), p.optimal_length) << to_string(algorithm);
      EXPECT_TRUE(validate(problem, result.plan.steps).valid);
    }
  }
}

// Larger problems: the default configuration's plans are valid; miconic p03's optimum is
// from A* with hmax (admissible), beyond what blind search does in a test.
TEST(AdlDomains, LargerProblemsSolveWithValidPlans) {
  for (const Problem& p : {Problem{"briefcase", "p03", 0}, Problem{"miconic", "p03", 22}}) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    const SolveResult result = solve_with(problem, SearchAlgorithm::LazyGreedy, HeuristicKind::FF, true);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_TRUE(validate(problem, result.plan.steps).valid);
    if (p.optimal_length == 0) continue;
    const SolveResult optimal = solve_with(problem, SearchAlgorithm::AStar, HeuristicKind::HMax, false);
    ASSERT_EQ(optimal.status, SearchStatus::Solved);
    EXPECT_EQ(optimal.plan.steps.size(), p.optimal_length);
    EXPECT_TRUE(validate(problem, optimal.plan.steps).valid);
  }
}

TEST(AdlDomains, LmCutIsRefusedAsUnsupported) {
  const PlanningProblem problem = load(kAdlProblems[2]);  // miconic: conditional effects
  try {
    solve_with(problem, SearchAlgorithm::AStar, HeuristicKind::LmCut, false);
    FAIL() << "no error";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.kind(), grammar::DiagnosticKind::Unsupported);
    EXPECT_NE(error.first().message.find("conditional effects"), std::string::npos);
    EXPECT_EQ(error.first().location.line, 13u);  // the stop action
  }
}

// LAMA's landmarks come from the STRIPS view of the conditional effects.
TEST(AdlDomains, LamaNamedSolvesEveryProblemWithLandmarks) {
  for (const Problem& p : kAdlProblems) expect_lama_solves(p);
}

TEST(AdlDomains, AnImpliedLmCutBecomesHmax) {
  for (const Problem& p : kAdlProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    SolveOptions options;
    options.search.algorithm = SearchAlgorithm::AStar;
    options.search.heuristic = HeuristicKind::LmCut;
    options.implied_heuristic = true;  // as `planner solve --optimal` without --heuristic
    const PlanningProblem problem = load(p);
    const SolveResult result = solve(problem, options);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_EQ(result.plan.steps.size(), p.optimal_length);
    // keys-doors has no conditional effects: LM-cut stays.
    EXPECT_EQ(result.configuration_note.empty(), p.domain == "keys-doors") << result.configuration_note;
  }
}

// The CLI's default search is lama-first: on conditional effects it gives way to lazy greedy
// search with FF (keys-doors has none and keeps lama-first), and the plans are valid.
TEST(AdlDomains, AnImpliedLamaFirstBecomesLazyGreedySearch) {
  for (const Problem& p : kAdlProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    SolveOptions options;
    options.search.algorithm = SearchAlgorithm::LamaFirst;
    options.implied_search = true;  // as `planner solve` without search options
    const PlanningProblem problem = load(p);
    const SolveResult result = solve(problem, options);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    const ValidationResult valid = validate(problem, result.plan.steps);
    EXPECT_TRUE(valid.valid) << valid.message;
    const bool lama_kept = p.domain == "keys-doors";
    EXPECT_EQ(result.configuration_note.empty(), lama_kept) << result.configuration_note;
    EXPECT_EQ(result.search_statistics.landmarks > 0, lama_kept);
  }
}

}  // namespace
}  // namespace lookahead::planner
