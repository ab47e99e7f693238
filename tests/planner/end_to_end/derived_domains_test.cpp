// The derived-predicate domains of pddl/adl (blocks-derived: `clear` derived and `above` the
// transitive closure of `on`; power-flow: `fed` a closure over closed switches, `safely-fed`
// negating the stratum-0 `dangerous`; irrigation: `watered` a closure read by the condition of
// a conditional effect): every problem solved by the default configuration and others, every
// plan valid; optimal lengths from breadth-first search, A* blind and A* hmax,
// which agree; LM-cut refused as unsupported unless it was only implied; LAMA's searches,
// named, solve them all.

#include <gtest/gtest.h>

#include <string>

#include "adl_problems.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

using adl_test::load;
using adl_test::Problem;
using adl_test::solve_with;

const Problem kDerivedProblems[] = {
    {"blocks-derived", "p01", 6}, {"blocks-derived", "p02", 6}, {"power-flow", "p01", 3},
    {"power-flow", "p02", 3},     {"irrigation", "p01", 3},     {"irrigation", "p02", 4},
};

TEST(DerivedDomains, TheDefaultConfigurationSolvesWithValidPlans) {
  for (const Problem& p : kDerivedProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    const SolveResult result = solve(problem);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    const ValidationResult valid = validate(problem, result.plan.steps);
    EXPECT_TRUE(valid.valid) << valid.message;
    EXPECT_GE(result.plan.steps.size(), p.optimal_length);
  }
}

TEST(DerivedDomains, EveryConfigurationSolvesWithValidPlans) {
  for (const Problem& p : kDerivedProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    for (auto [algorithm, heuristic, preferred] :
         {std::tuple{SearchAlgorithm::LazyGreedy, HeuristicKind::FF, true},
          std::tuple{SearchAlgorithm::EagerGreedy, HeuristicKind::HAdd, false},
          std::tuple{SearchAlgorithm::EagerGreedy, HeuristicKind::FF, true},
          std::tuple{SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::FF, false},
          std::tuple{SearchAlgorithm::LazyGreedy, HeuristicKind::GoalCount, false}}) {
      const SolveResult result = solve_with(problem, algorithm, heuristic, preferred);
      // Waiting too early in irrigation p02 grows f1 for good: enforced hill-climbing, which
      // never backtracks, may walk into that dead end and give up.
      if (algorithm == SearchAlgorithm::EnforcedHillClimbing && p.domain == "irrigation" &&
          result.status == SearchStatus::Exhausted) {
        continue;
      }
      ASSERT_EQ(result.status, SearchStatus::Solved) << to_string(algorithm);
      const ValidationResult valid = validate(problem, result.plan.steps);
      EXPECT_TRUE(valid.valid) << valid.message;
      EXPECT_GE(result.plan.steps.size(), p.optimal_length);
    }
  }
}

TEST(DerivedDomains, OptimalSearchesAgreeOnTheKnownLengths) {
  for (const Problem& p : kDerivedProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    const PlanningProblem problem = load(p);
    for (auto [algorithm, heuristic] :
         {std::pair{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind},
          std::pair{SearchAlgorithm::AStar, HeuristicKind::Blind},
          std::pair{SearchAlgorithm::AStar, HeuristicKind::HMax}}) {
      const SolveResult result = solve_with(problem, algorithm, heuristic, false);
      ASSERT_EQ(result.status, SearchStatus::Solved);
      EXPECT_EQ(result.plan.steps.size(), p.optimal_length) << to_string(algorithm);
      const ValidationResult valid = validate(problem, result.plan.steps);
      EXPECT_TRUE(valid.valid) << valid.message;
    }
  }
}

TEST(DerivedDomains, APlanViolatingADerivedPreconditionIsRejected) {
  const PlanningProblem blocks = load(kDerivedProblems[0]);  // c on b on a
  ValidationResult result = validate(blocks, {PlanStep{"unstack", {"b", "a"}}});
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.failed_step, 0u);
  EXPECT_NE(result.message.find("(clear b) is false"), std::string::npos) << result.message;
  // A plan whose steps are fine but whose derived goal does not hold.
  result = validate(blocks, {PlanStep{"unstack", {"c", "b"}}, PlanStep{"put-down", {"c"}}});
  EXPECT_FALSE(result.valid);
  EXPECT_NE(result.message.find("goal not satisfied"), std::string::npos) << result.message;
  // power-flow p02: a faulty line is fed, so the network is dangerous and nothing may close
  // (a negated derived precondition) until the faulty line is cut off.
  const PlanningProblem power = load(kDerivedProblems[3]);
  result = validate(power, {PlanStep{"close", {"w5"}}});
  EXPECT_FALSE(result.valid);
  EXPECT_NE(result.message.find("(not (dangerous)) is false"), std::string::npos) << result.message;
  result = validate(
      power, {PlanStep{"open", {"w2"}}, PlanStep{"close", {"w5"}}, PlanStep{"close", {"w4"}}});
  EXPECT_TRUE(result.valid) << result.message;
}

TEST(DerivedDomains, LmCutIsRefusedAtTheFirstAxiom) {
  const PlanningProblem problem = load(kDerivedProblems[2]);
  try {
    solve_with(problem, SearchAlgorithm::AStar, HeuristicKind::LmCut, false);
    FAIL() << "no error";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.kind(), grammar::DiagnosticKind::Unsupported);
    EXPECT_NE(error.first().message.find("derived predicates"), std::string::npos)
        << error.first().message;
    EXPECT_EQ(error.first().location.line, 24u);  // (:derived (fed ?l - line) ...)
  }
}

// Derived facts are landmarks too, reached by axioms rather than operators.
TEST(DerivedDomains, LamaNamedSolvesEveryProblem) {
  for (const Problem& p : kDerivedProblems) expect_lama_solves(p);
}

TEST(DerivedDomains, AnImpliedLmCutBecomesHmax) {
  for (const Problem& p : kDerivedProblems) {
    SCOPED_TRACE(p.domain + " " + p.problem);
    SolveOptions options;
    options.search.algorithm = SearchAlgorithm::AStar;
    options.search.heuristic = HeuristicKind::LmCut;
    options.implied_heuristic = true;  // as `planner solve --optimal` without --heuristic
    const SolveResult result = solve(load(p), options);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_EQ(result.plan.steps.size(), p.optimal_length);
    EXPECT_NE(result.configuration_note.find("derived predicates"), std::string::npos);
  }
}

}  // namespace
}  // namespace lookahead::planner
