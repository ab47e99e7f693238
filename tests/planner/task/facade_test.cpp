// The embedding API: loading, problems built in code, solving, plan I/O and validation.

#include <gtest/gtest.h>

#include <filesystem>

#include "../../project_paths.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
using lookahead::testing::kPddlDir;

PlanningProblem islands(const std::string& problem) {
  return load_files((kPddlDir / "unsolvable/islands-domain.pddl").string(),
                    (kPddlDir / "unsolvable" / problem).string());
}

std::vector<PlanStep> steps(const std::string& text) { return parse_ipc_plan(text, "<plan>"); }

TEST(Facade, SolvesAndValidatesAFileProblem) {
  const auto problem = load_files((kPddlDir / "boxes-doors/domain.pddl").string(),
                                  (kPddlDir / "boxes-doors/simple.pddl").string());
  EXPECT_GT(problem.parse_seconds, 0.0);
  const SolveResult result = solve(problem);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_FALSE(result.plan.steps.empty());
  EXPECT_TRUE(result.plan.unit_cost);
  EXPECT_EQ(result.plan.cost, static_cast<Cost>(result.plan.steps.size()));
  EXPECT_GT(result.facts, 0u);
  EXPECT_GT(result.operators, 0u);
  EXPECT_GE(result.total_seconds, result.grounding_statistics.ground_seconds);
  const ValidationResult validation = validate(problem, result.plan.steps);
  EXPECT_TRUE(validation.valid) << validation.message;
  EXPECT_EQ(validation.cost, result.plan.cost);
  // The IPC text of the plan reads back to the same steps.
  EXPECT_EQ(steps(to_ipc_plan(result.plan)), result.plan.steps);
}

TEST(Facade, OptimalSearchOnAProblemBuiltInCode) {
  const auto domain = load_files((kPddlDir / "unsolvable/islands-domain.pddl").string(),
                                 (kPddlDir / "unsolvable/islands.pddl").string())
                          .domain;
  // A one-way ring a -> b -> c -> d -> a: visiting c and returning to a takes the whole ring.
  const auto problem = make_problem(
      domain, "built", {{"a", "room"}, {"b", "room"}, {"c", "room"}, {"d", "room"}},
      {{"at", {"a"}}, {"door", {"a", "b"}}, {"door", {"b", "c"}}, {"door", {"c", "d"}},
       {"door", {"d", "a"}}},
      {{"visited", {"c"}}, {"at", {"a"}, false}, {"at", {"b"}, true}});
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::AStar;
  options.search.heuristic = HeuristicKind::LmCut;
  const SolveResult result = solve(problem, options);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  // a b c d a: four walks.
  EXPECT_EQ(result.plan.cost, 4);
  EXPECT_EQ(result.plan.steps.front(), (PlanStep{"walk", {"a", "b"}}));
  EXPECT_TRUE(validate(problem, result.plan.steps).valid);
}

TEST(Facade, MakeProblemChecksItsInput) {
  const auto domain = islands("islands.pddl").domain;
  EXPECT_THROW(make_problem(domain, "bad", {{"a", "room"}}, {{"at", {"zz"}}}, {}),
               grammar::ParseError);
  EXPECT_THROW(make_problem(domain, "bad", {{"a", "room"}}, {{"teleporter", {"a"}}}, {}),
               grammar::ParseError);
  EXPECT_THROW(make_problem(domain, "bad", {{"a", "room"}}, {{"at", {"a", "a"}}}, {}),
               grammar::ParseError);
}

TEST(Facade, RelaxedUnreachableGoalIsUnsolvableWithoutSearch) {
  const SolveResult result = solve(islands("islands.pddl"));
  EXPECT_EQ(result.status, SearchStatus::Unsolvable);
  EXPECT_FALSE(result.grounding_statistics.goal_relaxed_reachable);
  EXPECT_EQ(result.search_statistics.expanded, 0u);
  EXPECT_TRUE(result.plan.steps.empty());
}

TEST(Facade, OnlyExhaustiveSearchProvesUnsolvability) {
  for (const std::string name : {"one-way.pddl"}) {
    const auto problem = islands(name);
    GroundingStatistics stats;
    stats = ground(problem).statistics;
    EXPECT_TRUE(stats.goal_relaxed_reachable);
    SolveOptions options;
    options.search.algorithm = SearchAlgorithm::AStar;
    options.search.heuristic = HeuristicKind::Blind;
    const SolveResult result = solve(problem, options);
    EXPECT_EQ(result.status, SearchStatus::Unsolvable);
    EXPECT_GT(result.search_statistics.expanded, 0u);
  }
  const auto pigeons = load_files((kPddlDir / "unsolvable/pigeons-domain.pddl").string(),
                                  (kPddlDir / "unsolvable/pigeons-3-2.pddl").string());
  EXPECT_EQ(solve(pigeons).status, SearchStatus::Unsolvable);
}

TEST(Facade, SolveAGroundTaskDirectly) {
  const auto problem = islands("one-way.pddl");
  // Change the goal to something reachable: visit c only.
  auto reachable = problem;
  reachable.problem.goal.children.pop_back();
  const GroundTask task = ground(reachable).task.value();
  const SolveResult result = solve(task);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_EQ(result.plan.steps, steps("(walk a b)\n(walk b c)\n"));
  EXPECT_EQ(result.operators, task.operators.size());
}

TEST(Validate, NamesTheFirstFailingStepAndAtom) {
  const auto problem = islands("one-way.pddl");
  const auto result = validate(problem, steps("(walk a b)\n(walk a c)\n"));
  EXPECT_FALSE(result.valid);
  ASSERT_TRUE(result.failed_step.has_value());
  EXPECT_EQ(*result.failed_step, 1u);
  EXPECT_EQ(result.message, "step 2 (walk a c): precondition (at a) is false");
  const auto wrong_door = validate(problem, steps("(walk a c)"));
  EXPECT_EQ(wrong_door.message, "step 1 (walk a c): precondition (door a c) is false");
}

TEST(Validate, ReportsUnmetGoals) {
  const auto problem = islands("one-way.pddl");
  const auto result = validate(problem, steps("(walk a b) (walk b c)"));
  EXPECT_FALSE(result.valid);
  EXPECT_FALSE(result.failed_step.has_value());
  EXPECT_EQ(result.unmet_goals, (std::vector<std::string>{"(at a)"}));
  EXPECT_EQ(result.cost, 2);
  // The empty plan misses (visited c); (at a) holds initially.
  EXPECT_EQ(validate(problem, {}).unmet_goals, (std::vector<std::string>{"(visited c)"}));
}

TEST(Validate, RejectsUnknownActionsObjectsArityAndTypes) {
  const auto problem = load_files((kPddlDir / "unsolvable/pigeons-domain.pddl").string(),
                                  (kPddlDir / "unsolvable/pigeons-3-2.pddl").string());
  EXPECT_EQ(validate(problem, steps("(fly p1 h1)")).message, "step 1 (fly p1 h1): unknown action 'fly'");
  EXPECT_EQ(validate(problem, steps("(settle p1)")).message,
            "step 1 (settle p1): action 'settle' takes 2 arguments, got 1");
  EXPECT_EQ(validate(problem, steps("(settle p9 h1)")).message,
            "step 1 (settle p9 h1): unknown object 'p9'");
  EXPECT_EQ(validate(problem, steps("(settle h1 p1)")).message,
            "step 1 (settle h1 p1): argument 'h1' of ?p is not of type pigeon");
  // The negative precondition: h1 is occupied after the first step.
  const auto occupied = validate(problem, steps("(settle p1 h1) (settle p2 h1)"));
  EXPECT_EQ(occupied.message, "step 2 (settle p2 h1): precondition (not (occupied h1)) is false");
  // A valid prefix that leaves a pigeon unsettled.
  const auto partial = validate(problem, steps("(settle p1 h1) (settle p2 h2)"));
  EXPECT_EQ(partial.unmet_goals, (std::vector<std::string>{"(settled p3)"}));
}

TEST(PlanFiles, IpcFormatAndErrors) {
  Plan plan;
  plan.steps = {{"move", {"a", "b"}}, {"noop", {}}};
  plan.cost = 7;
  plan.unit_cost = false;
  EXPECT_EQ(to_ipc_plan(plan), "(move a b)\n(noop)\n; cost = 7 (general cost)\n");
  plan.unit_cost = true;
  plan.cost = 2;
  EXPECT_EQ(to_ipc_plan(plan), "(move a b)\n(noop)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(steps("; comment\n\n  (MOVE A  B) ; trailing\n(noop)\n; cost = 2 (unit cost)\n"),
            plan.steps);
  try {
    steps("(move a b)\n  move c d\n");
    FAIL() << "expected a ParseError";
  } catch (const grammar::ParseError& error) {
    EXPECT_EQ(error.first().location.file, "<plan>");
    EXPECT_EQ(error.first().location.line, 2u);
    EXPECT_EQ(error.first().location.column, 3u);
  }
  try {
    steps("(move a b)\n(move c d\n");
    FAIL() << "expected a ParseError";
  } catch (const grammar::ParseError& error) {
    EXPECT_EQ(error.first().location.line, 2u);
    EXPECT_EQ(error.first().location.column, 1u);
  }
}

}  // namespace
}  // namespace lookahead::planner
