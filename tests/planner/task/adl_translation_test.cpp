// ADL at translation and grounding: quantifiers expanded over typed objects and constants,
// existentials as hidden parameters, disjunctions split into schemas of one name,
// conditional effects kept (nested forall/when), and the validator's reading of them.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

const char* kDomain = R"(
(define (domain rooms)
  (:requirements :adl :typing)
  (:types room - object box - object heavy - box)
  (:constants hall - room)
  (:predicates (at ?b - box ?r - room) (open ?r - room) (robot ?r - room) (marked ?b - box)
               (clean ?r - room) (lit ?r - room))
  (:action walk :parameters (?from ?to - room)
    :precondition (and (robot ?from) (not (= ?from ?to))
                       (or (open ?to) (= ?to hall))
                       (forall (?b - heavy) (not (at ?b ?to))))
    :effect (and (robot ?to) (not (robot ?from))))
  (:action sweep :parameters (?r - room)
    :precondition (and (robot ?r) (exists (?b - box) (and (at ?b ?r) (marked ?b))))
    :effect (and (clean ?r)
                 (forall (?b - box) (when (at ?b ?r) (and (not (marked ?b))
                   (forall (?s - room) (when (and (open ?s) (not (= ?s ?r))) (and (at ?b ?s) (not (at ?b ?r))))))))))
  (:action light :parameters (?r - room)
    :precondition (imply (clean ?r) (open ?r))
    :effect (forall (?s - room) (lit ?s))))
)";

const char* kAdlProblem = R"(
(define (problem rooms-1) (:domain rooms)
  (:objects r1 r2 - room b1 - box h1 - heavy)
  (:init (robot hall) (open r1) (at b1 hall) (marked b1) (at h1 r2))
  (:goal (and (robot r1) (forall (?b - box) (not (marked ?b))))))
)";

const LiftedSchema* schema(const LiftedTask& task, const std::string& name, std::size_t k = 0) {
  for (const auto& s : task.schemas) {
    if (s.name == name && k-- == 0) return &s;
  }
  return nullptr;
}

std::size_t count(const LiftedTask& task, const std::string& name) {
  return static_cast<std::size_t>(std::count_if(task.schemas.begin(), task.schemas.end(),
                                                [&](const LiftedSchema& s) { return s.name == name; }));
}

TEST(AdlTranslation, DisjunctionsSplitAndUniversalsExpandOverTypedObjects) {
  const PlanningProblem problem = load_strings(kDomain, kAdlProblem);
  const LiftedTask task = translate(problem.domain, problem.problem);
  // (or (open ?to) (= ?to hall)): two schemas; the universal over heavy boxes is h1 only.
  ASSERT_EQ(count(task, "walk"), 2u);
  const LiftedSchema& open = *schema(task, "walk", 0);
  const LiftedSchema& hall = *schema(task, "walk", 1);
  EXPECT_EQ(open.arity, 2u);
  EXPECT_EQ(open.parameters.size(), 2u);
  ASSERT_EQ(open.precondition.negative.size(), 1u);  // (not (at h1 ?to))
  EXPECT_EQ(open.precondition.negative[0].arguments[0].index, task.find_object("h1"));
  ASSERT_EQ(hall.precondition.equal.size(), 1u);
  EXPECT_EQ(hall.precondition.equal[0].second.index, task.find_object("hall"));
  // (imply (clean ?r) (open ?r)) is (or (not (clean ?r)) (open ?r)).
  ASSERT_EQ(count(task, "light"), 2u);
  EXPECT_EQ(schema(task, "light", 0)->precondition.negative.size(), 1u);
  EXPECT_EQ(schema(task, "light", 1)->precondition.positive.size(), 1u);
  // The goal's universal covers boxes and heavy boxes: two negative literals.
  EXPECT_EQ(task.goal.negative.size(), 2u);
}

TEST(AdlTranslation, ExistentialsBecomeHiddenParameters) {
  const PlanningProblem problem = load_strings(kDomain, kAdlProblem);
  const LiftedTask task = translate(problem.domain, problem.problem);
  const LiftedSchema& sweep = *schema(task, "sweep");
  EXPECT_EQ(sweep.arity, 1u);
  ASSERT_EQ(sweep.parameters.size(), 2u);
  EXPECT_EQ(sweep.parameters[1].name, "b");
  EXPECT_EQ(sweep.parameters[1].objects.size(), 2u);  // b1 and h1 (heavy is a box)
}

TEST(AdlTranslation, NestedForallWhenEffectsStayConditional) {
  const PlanningProblem problem = load_strings(kDomain, kAdlProblem);
  const LiftedTask task = translate(problem.domain, problem.problem);
  const LiftedSchema& sweep = *schema(task, "sweep");
  ASSERT_EQ(sweep.add_effects.size(), 1u);  // (clean ?r)
  ASSERT_EQ(sweep.conditional_effects.size(), 2u);
  // Inner effects are emitted first: the move (over ?b ?s), then the unmark (over ?b).
  const auto& unmark = sweep.conditional_effects[1];
  EXPECT_EQ(unmark.variables.size(), 1u);  // ?b
  EXPECT_EQ(unmark.condition.positive.size(), 1u);
  EXPECT_EQ(unmark.delete_effects.size(), 1u);
  const auto& move = sweep.conditional_effects[0];
  EXPECT_EQ(move.variables.size(), 2u);  // ?b ?s
  EXPECT_EQ(move.condition.positive.size(), 2u);
  EXPECT_EQ(move.condition.not_equal.size(), 1u);
  EXPECT_EQ(move.delete_effects.size(), 1u);
  // An unconditional forall effect: a conditional effect without a condition.
  ASSERT_EQ(schema(task, "light")->conditional_effects.size(), 1u);
  EXPECT_TRUE(schema(task, "light")->conditional_effects[0].condition.positive.empty());
}

TEST(AdlGrounding, ConditionalEffectsAreGroundedByReachabilityAndMergedWhenUnconditional) {
  const PlanningProblem problem = load_strings(kDomain, kAdlProblem);
  const GroundTask task = ground(translate(problem.domain, problem.problem)).task.value();
  EXPECT_FALSE(task.has_conditional_effects() && !task.mutex_groups.empty());
  const GroundOperator* light = nullptr;
  const GroundOperator* sweep = nullptr;
  for (const auto& op : task.operators) {
    if (op.name == "light r1") light = &op;
    if (op.name == "sweep hall") sweep = &op;
  }
  // forall (?s) (lit ?s): plain adds for all three rooms.
  ASSERT_NE(light, nullptr);
  EXPECT_TRUE(light->conditional_effects.empty());
  EXPECT_EQ(light->add_effects.size(), 3u);
  // sweep hall (the hidden ?b is b1, the only marked box): its name has the action's own
  // argument only; its conditional effects are over boxes at hall, moving them to r1.
  ASSERT_NE(sweep, nullptr);
  EXPECT_EQ(sweep->arguments.size(), 1u);
  // (at b1 hall) is deleted by the move: a real condition. (at h1 hall) is never reached.
  ASSERT_EQ(sweep->conditional_effects.size(), 2u);
  for (const auto& effect : sweep->conditional_effects) {
    ASSERT_EQ(effect.conditions.size(), 1u);
    EXPECT_EQ(task.fact_names[effect.conditions[0]], "(at b1 hall)");
  }
  // (at b1 r1) is reachable only through sweep's conditional effect.
  EXPECT_NE(std::find(task.fact_names.begin(), task.fact_names.end(), "(at b1 r1)"),
            task.fact_names.end());
  // (open r2) never holds: nothing moves to r2.
  EXPECT_EQ(std::find(task.fact_names.begin(), task.fact_names.end(), "(at b1 r2)"),
            task.fact_names.end());
}

TEST(AdlGrounding, SolvesAndTheValidatorReadsConditionalEffects) {
  const PlanningProblem problem = load_strings(kDomain, kAdlProblem);
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::BreadthFirst;
  const SolveResult result = solve(problem, options);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  // sweep hall (unmarks b1, moves it to r1), walk hall r1.
  ASSERT_EQ(result.plan.steps.size(), 2u);
  EXPECT_EQ(result.plan.steps[0], (PlanStep{"sweep", {"hall"}}));
  EXPECT_TRUE(validate(problem, result.plan.steps).valid);
  // Walking first leaves b1 marked; sweeping r1 then is not possible (no marked box there).
  const ValidationResult wrong = validate(problem, {{"walk", {"hall", "r1"}}, {"sweep", {"r1"}}});
  EXPECT_FALSE(wrong.valid);
  EXPECT_EQ(wrong.failed_step, 1u);
  // Walking into r2 is refused: h1 (heavy) is there.
  EXPECT_FALSE(validate(problem, {{"walk", {"hall", "r2"}}}).valid);
  // Without the sweep the goal's universal fails.
  const ValidationResult unswept = validate(problem, {{"walk", {"hall", "r1"}}});
  EXPECT_FALSE(unswept.valid);
  EXPECT_EQ(unswept.unmet_goals, (std::vector<std::string>{"(not (marked b1))"}));
}

TEST(AdlGrounding, ExistentialsOverStaticFactsGroundEachActionOnce) {
  const char* domain = R"(
(define (domain hub)
  (:requirements :adl)
  (:predicates (link ?a ?b) (here ?a) (seen ?a))
  (:action look :parameters (?a)
    :precondition (and (here ?a) (or (exists (?b) (link ?a ?b)) (exists (?b) (link ?b ?a))))
    :effect (seen ?a)))
)";
  const char* problem = R"(
(define (problem hub-1) (:domain hub) (:objects c x y z)
  (:init (here c) (link c x) (link c y) (link z c) (link x y))
  (:goal (seen c)))
)";
  const PlanningProblem loaded = load_strings(domain, problem);
  const LiftedTask lifted = translate(loaded.domain, loaded.problem);
  ASSERT_EQ(lifted.schemas.size(), 2u);
  // Three bindings of ?b over two schemas, one operator.
  const GroundTask task = ground(lifted).task.value();
  ASSERT_EQ(task.operators.size(), 1u);
  EXPECT_EQ(task.operators[0].name, "look c");
}

// A precondition whose DNF has 2^9 disjuncts: made linear with a derived predicate (the
// universal becomes the negation of an existential rule), solved, and the plan valid.
TEST(AdlTranslation, TooLargePreconditionsBecomeDerivedPredicates) {
  std::string objects;
  for (int i = 0; i < 7; ++i) objects += " r" + std::to_string(i + 3);
  const std::string problem_text = std::string(kAdlProblem)
                                       .replace(std::string(kAdlProblem).find("r1 r2 - room"), 12,
                                                "r1 r2" + objects + " - room");
  std::string wide = std::string(kDomain).replace(
      std::string(kDomain).find("(imply (clean ?r) (open ?r))"), 28,
      "(forall (?s - room) (or (open ?s) (clean ?s) (= ?s hall)))");
  // The goal needs light (lit r1): every room open or clean first.
  const std::string lit_goal = std::string(problem_text).replace(
      problem_text.find("(:goal (and (robot r1)"), 22, "(:goal (and (lit r1) (robot r1)");
  const PlanningProblem problem = load_strings(wide, lit_goal);
  const LiftedTask task = translate(problem.domain, problem.problem);
  ASSERT_EQ(task.axioms.size(), 1u);
  EXPECT_EQ(task.axioms[0].parameters.size(), 1u);  // ?s of the existential
  EXPECT_EQ(task.predicates[task.axioms[0].predicate].name.rfind("__pre-", 0), 0u);
  // r2 .. r9 are neither open nor clean: light's precondition is false.
  EXPECT_FALSE(validate(problem, {PlanStep{"light", {"r1"}}}).valid);
  // With every room open, the light action is applicable.
  std::string open_rooms = "(open r1) (open r2)";
  for (int i = 0; i < 7; ++i) open_rooms += " (open r" + std::to_string(i + 3) + ")";
  const std::string all_open =
      std::string(lit_goal).replace(lit_goal.find("(open r1)"), 9, open_rooms);
  const PlanningProblem open = load_strings(wide, all_open);
  const SolveResult solved = solve(open);
  ASSERT_EQ(solved.status, SearchStatus::Solved);
  EXPECT_TRUE(validate(open, solved.plan.steps).valid);
  // The same universal as a goal (with lit r1): a derived goal, and validate decides it by
  // the goal formula.
  std::string wide_goal = all_open;
  const std::string goal_start = "(:goal (and (lit r1) (robot r1)";
  wide_goal.replace(wide_goal.find(goal_start), goal_start.size(),
                    "(:goal (and (lit r1) (forall (?s - room) (or (open ?s) (clean ?s))) (robot r1)");
  const PlanningProblem goal_problem = load_strings(wide, wide_goal);
  const SolveResult goal_solved = solve(goal_problem);
  ASSERT_EQ(goal_solved.status, SearchStatus::Solved);
  const ValidationResult valid = validate(goal_problem, goal_solved.plan.steps);
  EXPECT_TRUE(valid.valid) << valid.message;
  EXPECT_FALSE(validate(goal_problem, {}).valid);  // lit r1 is not true initially
}

TEST(AdlTranslation, DisjunctiveGoalsBecomeGoalSchemasLeftOutOfPlans) {
  const std::string either =
      std::string(kAdlProblem)
          .replace(std::string(kAdlProblem).find("(:goal (and"), 11, "(:goal (or");
  const PlanningProblem problem = load_strings(kDomain, either);
  const LiftedTask task = translate(problem.domain, problem.problem);
  // (or (robot r1) (forall (?b - box) (not (marked ?b)))): two disjuncts.
  EXPECT_EQ(count(task, "__goal"), 2u);
  ASSERT_EQ(task.goal.positive.size(), 1u);
  EXPECT_EQ(task.predicates[task.goal.positive[0].predicate].name, "__goal");
  EXPECT_EQ(instance_cost(task, *schema(task, "__goal"), {}), 0);
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::BreadthFirst;
  const SolveResult result = solve(problem, options);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  // Either disjunct takes one step (walk hall r1, or sweep hall); the goal operator is no step.
  ASSERT_EQ(result.plan.steps.size(), 1u);
  EXPECT_EQ(result.plan.cost, 1);
  EXPECT_EQ(result.plan_operators.size(), 1u);
  EXPECT_TRUE(validate(problem, result.plan.steps).valid);
  const ValidationResult empty = validate(problem, {});
  EXPECT_FALSE(empty.valid);
  EXPECT_EQ(empty.unmet_goals, (std::vector<std::string>{"(the goal formula)"}));
}

}  // namespace
}  // namespace lookahead::planner
