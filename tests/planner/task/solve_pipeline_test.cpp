// The one solve pipeline: its phases reported in order to the observer, the result carrying
// what the program and the executor need, one time budget for the whole run.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "../../project_paths.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
using lookahead::testing::kPddlDir;

PlanningProblem boxes() {
  return load_files((kPddlDir / "boxes-doors/domain.pddl").string(),
                    (kPddlDir / "boxes-doors/simple.pddl").string());
}

struct Recorder {
  std::vector<std::pair<char, SolvePhase>> events;  // 's'tart or 'e'nd
  SolveObserver observer;
  Recorder() {
    observer.on_phase_start = [this](SolvePhase phase) { events.push_back({'s', phase}); };
    observer.on_phase_end = [this](SolvePhase phase, const SolveResult& so_far) {
      events.push_back({'e', phase});
      if (phase == SolvePhase::Ground && !so_far.unsolvable_by_grounding) {
        EXPECT_GT(so_far.facts, 0u);
        EXPECT_TRUE(so_far.task);
      }
    };
  }
};

TEST(SolvePipeline, ReportsEveryPhaseInOrder) {
  Recorder recorder;
  SolveOptions options;
  options.observer = &recorder.observer;
  const SolveResult result = solve(boxes(), options);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  const std::vector<std::pair<char, SolvePhase>> expected = {
      {'e', SolvePhase::Parse},     {'s', SolvePhase::Translate}, {'e', SolvePhase::Translate},
      {'s', SolvePhase::Ground},    {'e', SolvePhase::Ground},    {'s', SolvePhase::Search},
      {'e', SolvePhase::Search},    {'s', SolvePhase::Render},    {'e', SolvePhase::Render},
  };
  EXPECT_EQ(recorder.events, expected);
  EXPECT_EQ(to_string(SolvePhase::Translate), "translate");
}

TEST(SolvePipeline, ResultHoldsTheTaskAndThePlanAsIds) {
  const SolveResult result = solve(boxes());
  ASSERT_EQ(result.status, SearchStatus::Solved);
  ASSERT_TRUE(result.task);
  EXPECT_EQ(result.facts, result.task->num_facts());
  EXPECT_EQ(result.operators, result.task->operators.size());
  EXPECT_EQ(result.mutex_groups, result.task->mutex_groups.size());
  ASSERT_EQ(result.plan_operators.size(), result.plan.steps.size());
  Cost cost = 0;
  for (OperatorId id : result.plan_operators) cost += result.task->operators.at(id).cost;
  EXPECT_EQ(cost, result.plan.cost);
  EXPECT_GE(result.total_seconds, result.parse_seconds);
}

TEST(SolvePipeline, EveryFactAndOperatorIsStructuredAndNamedFromItsIds) {
  const SolveResult result =
      solve(load_files((kPddlDir / "ipc-extra/zenotravel/domain.pddl").string(),
                       (kPddlDir / "ipc-extra/zenotravel/p01.pddl").string()));
  ASSERT_EQ(result.status, SearchStatus::Solved);
  const GroundTask& task = *result.task;
  ASSERT_EQ(task.fact_atoms.size(), task.num_facts());
  for (FactId f = 0; f < task.num_facts(); ++f) {
    const NamedAtom atom = named_atom(task, f);
    std::string name = "(" + atom.predicate;
    for (const auto& argument : atom.arguments) name += " " + argument;
    EXPECT_EQ(name + ")", task.fact_names[f]);
  }
  for (OperatorId o = 0; o < task.operators.size(); ++o) {
    const PlanStep step = plan_step(task, o);
    std::string name = step.name;
    for (const auto& argument : step.arguments) name += " " + argument;
    EXPECT_EQ(name, task.operators[o].name);
  }
  for (std::size_t k = 0; k < result.plan_operators.size(); ++k) {
    EXPECT_EQ(result.plan.steps[k], plan_step(task, result.plan_operators[k]));
  }
}

TEST(SolvePipeline, GroundingVerdictStopsBeforeTheSearch) {
  Recorder recorder;
  SolveOptions options;
  options.observer = &recorder.observer;
  const SolveResult result =
      solve(load_files((kPddlDir / "unsolvable/islands-domain.pddl").string(),
                       (kPddlDir / "unsolvable/islands.pddl").string()),
            options);
  EXPECT_EQ(result.status, SearchStatus::Unsolvable);
  EXPECT_TRUE(result.unsolvable_by_grounding);
  EXPECT_FALSE(result.task);
  EXPECT_EQ(recorder.events.back(), (std::pair<char, SolvePhase>{'e', SolvePhase::Ground}));
}

TEST(SolvePipeline, TheTimeLimitCoversParsingToo) {
  PlanningProblem problem = boxes();
  problem.parse_seconds = 10.0;  // as if parsing had taken the whole budget
  Recorder recorder;
  SolveOptions options;
  options.search.time_limit = std::chrono::duration<double>(5.0);
  options.observer = &recorder.observer;
  const SolveResult result = solve(problem, options);
  EXPECT_EQ(result.status, SearchStatus::OutOfTime);
  EXPECT_EQ(recorder.events.size(), 1u);  // parse only: nothing else was started
}

TEST(SolvePipeline, TranslationErrorsKeepTheSourceTexts) {
  const PlanningProblem problem = load_strings(
      "(define (domain d) (:requirements :adl) (:constants c1 c2 c3 c4 c5 c6 c7)\n"
      "  (:predicates (p ?x) (q ?x))\n"
      "  (:action a :parameters (?x) :effect (when (forall (?y) (or (p ?y) (q ?y))) (p ?x))))",
      "(define (problem p) (:domain d) (:objects o) (:init (q o)) (:goal (p o)))", {}, "d.pddl",
      "p.pddl");
  try {
    solve(problem);
    FAIL() << "no error";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.kind(), grammar::DiagnosticKind::Unsupported);
    const std::string text = error.sources().render(error.diagnostics());
    EXPECT_NE(text.find("d.pddl:3:"), std::string::npos) << text;
    EXPECT_NE(text.find("^"), std::string::npos) << text;
  }
}

// Twelve lamps, on at first, that can be switched off and on again (a negative
// precondition), and a goal of negative atoms alone. The heuristics see the goal through the
// complement facts; without them FF is 0 everywhere and the search blind (3,684 expansions and a
// plan of 58 steps before the complements).
TEST(SolvePipeline, NegativeGoalsAndPreconditionsGuideTheHeuristics) {
  std::string objects, init, goal;
  for (int i = 0; i < 12; ++i) {
    const std::string lamp = "l" + std::to_string(i);
    objects += " " + lamp;
    init += " (on " + lamp + ")";
    goal += " (not (on " + lamp + "))";
  }
  const PlanningProblem problem = load_strings(
      "(define (domain lamps) (:requirements :strips :negative-preconditions)\n"
      "  (:predicates (on ?l))\n"
      "  (:action off :parameters (?l) :precondition (on ?l) :effect (not (on ?l)))\n"
      "  (:action on :parameters (?l) :precondition (not (on ?l)) :effect (on ?l)))",
      "(define (problem p) (:domain lamps) (:objects" + objects + ") (:init" + init +
          ") (:goal (and" + goal + ")))");
  const SolveResult result = solve(problem);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_EQ(result.plan.steps.size(), 12u);
  EXPECT_GT(result.search_statistics.initial_h, 0);
  EXPECT_LE(result.search_statistics.expanded, 40u);
  ASSERT_TRUE(result.task);
  EXPECT_EQ(result.task->negated_facts.size(), 12u);  // (on l) needed false by on and the goal
  EXPECT_TRUE(result.task->negative_goal.empty());
}

}  // namespace
}  // namespace lookahead::planner
