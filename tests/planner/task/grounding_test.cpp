// Grounding by relaxed reachability on small hand-made problems: exact fact and operator
// counts, static predicates gone, equality pruning, always-true facts dropped, unreachable
// goals detected, mutex groups.

#include <gtest/gtest.h>

#include <algorithm>
#include <span>

#include "ast_builders.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

using namespace testing;

std::vector<std::string> operator_names(const GroundTask& task) {
  std::vector<std::string> names;
  for (const auto& op : task.operators) names.push_back(op.name);
  std::sort(names.begin(), names.end());
  return names;
}

FactId fact(const GroundTask& task, const std::string& name) {
  auto it = std::find(task.fact_names.begin(), task.fact_names.end(), name);
  EXPECT_NE(it, task.fact_names.end()) << name;
  return static_cast<FactId>(it - task.fact_names.begin());
}

bool sorted_unique(std::span<const FactId> facts) {
  return std::adjacent_find(facts.begin(), facts.end(), std::greater_equal<>()) == facts.end();
}

TEST(Grounding, ReachableOperatorsOnlyStaticsGoneEqualityPruned) {
  // l2 has a self loop (pruned by (not (= ?from ?to))); l4 is reachable from nowhere.
  const auto problem = robot_problem({"l1", "l2", "l3", "l4"},
                                     {{"l1", "l2"}, {"l2", "l3"}, {"l2", "l2"}, {"l4", "l1"}},
                                     "l1", "l3");
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(robot_domain(), problem));
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  EXPECT_EQ(operator_names(task), (std::vector<std::string>{"move r l1 l2", "move r l2 l3"}));
  // Only (at r l1..l3): adjacent is static and gone, (at r l4) is unreachable.
  EXPECT_EQ(task.fact_names,
            (std::vector<std::string>{"(at r l1)", "(at r l2)", "(at r l3)"}));
  EXPECT_EQ(stats.reachable_atoms, 7u);  // 4 adjacent + 3 at
  EXPECT_EQ(stats.fluent_facts, 3u);
  EXPECT_EQ(stats.operators, 2u);
  EXPECT_TRUE(stats.goal_relaxed_reachable);
  EXPECT_EQ(task.initial_state, (std::vector<FactId>{fact(task, "(at r l1)")}));
  EXPECT_EQ(task.goal, (std::vector<FactId>{fact(task, "(at r l3)")}));
  for (const auto& op : task.operators) {
    ASSERT_EQ(op.preconditions.size(), 1u);  // (adjacent ..) vanished
    EXPECT_EQ(op.add_effects.size(), 1u);
    EXPECT_EQ(op.delete_effects.size(), 1u);
    EXPECT_EQ(op.cost, 1);
  }
  // The robot is at exactly one place: one mutex group over all three facts.
  ASSERT_EQ(task.mutex_groups.size(), 1u);
  EXPECT_EQ(task.mutex_groups[0].size(), 3u);
}

TEST(Grounding, UnreachableGoalIsDetected) {
  const auto problem =
      robot_problem({"l1", "l2", "l3"}, {{"l1", "l2"}, {"l3", "l1"}}, "l1", "l3");
  const GroundingResult grounded = ground(translate(robot_domain(), problem));
  EXPECT_FALSE(grounded.goal_relaxed_reachable);
  EXPECT_FALSE(grounded.statistics.goal_relaxed_reachable);
  // No task comes back: nothing a search could mistake for the original task.
  EXPECT_FALSE(grounded.task.has_value());
  EXPECT_EQ(grounded.statistics.operators, 0u);
}

TEST(Grounding, StaticGoalAndEqualityGoalAreEvaluated) {
  auto problem = robot_problem({"l1", "l2"}, {{"l1", "l2"}}, "l1", "l2");
  problem.goal.children.push_back(c_atom("adjacent", {obj("l1"), obj("l2")}));  // static, true
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(robot_domain(), problem));
  stats = grounded_task.statistics;
  GroundTask task = grounded_task.task.value();
  EXPECT_TRUE(stats.goal_relaxed_reachable);
  EXPECT_EQ(task.goal.size(), 1u);
  problem.goal.children.push_back(c_atom("adjacent", {obj("l2"), obj("l1")}));  // static, false
  stats = ground(translate(robot_domain(), problem)).statistics;
  EXPECT_FALSE(stats.goal_relaxed_reachable);
}

// Two robots, a negative precondition (a target must be free) and a fact that is added but
// never deleted (visited): when true initially it is always true and vanishes.
ast::Domain visit_domain() {
  ast::Domain d = robot_domain();
  d.predicates.push_back(predicate("visited", {typed("l", {"location"})}));
  d.predicates.push_back(predicate("free", {typed("l", {"location"})}));
  d.actions[0].precondition.children.push_back(c_atom("visited", {var("from")}));
  d.actions[0].precondition.children.push_back(
      c_not(c_atom("at", {obj("r2"), var("to")})));  // r2 is a constant
  d.actions[0].effect.children.push_back(e_add("visited", {var("to")}));
  d.constants = {typed("r2", {"robot"})};
  return d;
}

TEST(Grounding, AlwaysTrueFactsDroppedNegativePreconditionsBecomeComplements) {
  auto problem = robot_problem({"l1", "l2"}, {{"l1", "l2"}, {"l2", "l1"}}, "l1", "l1");
  problem.init.push_back(init_atom("visited", {"l1"}));
  problem.init.push_back(init_atom("at", {"r2", "l2"}));
  problem.goal = c_and({c_atom("visited", {obj("l2")}), c_atom("at", {obj("r"), obj("l1")})});
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(visit_domain(), problem));
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  // move r l1 l2 is blocked in reality (r2 is at l2) but the relaxation ignores fluent
  // negative preconditions; r2 can also move: move r2 l2 l1.
  EXPECT_EQ(operator_names(task), (std::vector<std::string>{"move r l1 l2", "move r l2 l1",
                                                            "move r2 l1 l2", "move r2 l2 l1"}));
  // (visited l1) is initially true and never deleted: gone. (visited l2) stays.
  EXPECT_EQ(std::count(task.fact_names.begin(), task.fact_names.end(), "(visited l1)"), 0);
  const FactId visited_l2 = fact(task, "(visited l2)");
  const FactId r2_at_l2 = fact(task, "(at r2 l2)");
  // Moves need (at r2 ?to) false: two complements.
  EXPECT_EQ(task.num_facts(), 7u);  // 4 at + (visited l2) + (not (at r2 l1)), (not (at r2 l2))
  const FactId not_r2_at_l2 = fact(task, "(not (at r2 l2))");
  const FactId not_r2_at_l1 = fact(task, "(not (at r2 l1))");
  EXPECT_EQ(task.negated_facts, (std::vector<FactId>{std::min(not_r2_at_l1, not_r2_at_l2),
                                                     std::max(not_r2_at_l1, not_r2_at_l2)}));
  EXPECT_TRUE(task.is_negated_fact(not_r2_at_l2));
  EXPECT_FALSE(task.is_negated_fact(r2_at_l2));
  // r2 stands at l2 initially: its complement is false there, true for l1.
  EXPECT_FALSE(
      std::binary_search(task.initial_state.begin(), task.initial_state.end(), not_r2_at_l2));
  EXPECT_TRUE(
      std::binary_search(task.initial_state.begin(), task.initial_state.end(), not_r2_at_l1));
  for (const auto& op : task.operators) {
    EXPECT_TRUE(sorted_unique(op.preconditions));
    EXPECT_TRUE(sorted_unique(op.add_effects));
    EXPECT_TRUE(sorted_unique(op.delete_effects));
    EXPECT_TRUE(op.negative_preconditions.empty());
    if (op.name == "move r l1 l2") {
      // (at r l1) and (not (at r2 l2)); (visited l1) always true
      EXPECT_EQ(op.preconditions.size(), 2u);
      EXPECT_TRUE(
          std::binary_search(op.preconditions.begin(), op.preconditions.end(), not_r2_at_l2));
    }
    if (op.name == "move r l2 l1") {
      EXPECT_EQ(op.preconditions.size(), 3u);  // (at r l2) (visited l2) (not (at r2 l1))
      // (visited l1) is always true, adding it is dropped.
      EXPECT_EQ(op.add_effects.size(), 1u);
    }
    if (op.name == "move r2 l1 l2") {
      // Its effects on (at r2 ?) carry over to their complements, the other way round.
      EXPECT_TRUE(std::binary_search(op.add_effects.begin(), op.add_effects.end(), not_r2_at_l1));
      EXPECT_TRUE(
          std::binary_search(op.delete_effects.begin(), op.delete_effects.end(), not_r2_at_l2));
    }
  }
  EXPECT_EQ(task.goal.size(), 2u);
  EXPECT_TRUE(std::binary_search(task.goal.begin(), task.goal.end(), visited_l2));
}

TEST(Grounding, ParametersWithoutPositivePreconditionComeFromTheirType) {
  // (teleport ?r - robot ?to - location): pre (not (at ?r ?to)), eff (at ?r ?to).
  ast::Domain d = robot_domain();
  d.actions.push_back(action("teleport", {typed("r", {"robot"}), typed("to", {"location"})},
                             c_not(c_atom("at", {var("r"), var("to")})),
                             e_add("at", {var("r"), var("to")})));
  const auto problem = robot_problem({"l1", "l2", "l3"}, {}, "l1", "l3");
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(d, problem));
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  // teleport r l1 needs (at r l1) false, but nothing ever deletes it: dropped. move has no
  // adjacent atom to join with: never instantiated.
  EXPECT_EQ(operator_names(task), (std::vector<std::string>{"teleport r l2", "teleport r l3"}));
  EXPECT_EQ(task.fact_names, (std::vector<std::string>{"(at r l2)", "(at r l3)", "(not (at r l2))",
                                                       "(not (at r l3))"}));
  EXPECT_TRUE(stats.goal_relaxed_reachable);
  // teleport adds without deleting: (at r ?) is no longer a mutex group.
  EXPECT_TRUE(task.mutex_groups.empty());
}

TEST(Grounding, JoinsOverSeveralPreconditions) {
  // A chain of k edges; the two-step move (hop ?r ?a ?b ?c) needs (at ?r ?a) and two edges.
  ast::Domain d = robot_domain();
  d.actions.push_back(action(
      "hop",
      {typed("r", {"robot"}), typed("a", {"location"}), typed("b", {"location"}),
       typed("c", {"location"})},
      c_and({c_atom("adjacent", {var("b"), var("c")}), c_atom("at", {var("r"), var("a")}),
             c_atom("adjacent", {var("a"), var("b")})}),
      e_and({e_add("at", {var("r"), var("c")}), e_del("at", {var("r"), var("a")})})));
  std::vector<std::string> locations;
  std::vector<std::pair<std::string, std::string>> edges;
  const int k = 30;
  for (int i = 0; i <= k; ++i) locations.push_back("l" + std::to_string(i));
  for (int i = 0; i < k; ++i) edges.emplace_back(locations[i], locations[i + 1]);
  const auto problem = robot_problem(locations, edges, "l0", "l" + std::to_string(k));
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(d, problem));
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  // k moves and k-1 hops, each exactly once.
  EXPECT_EQ(task.operators.size(), static_cast<std::size_t>(2 * k - 1));
  const auto names = operator_names(task);
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  EXPECT_EQ(std::count(names.begin(), names.end(), "hop r l0 l1 l2"), 1);
  EXPECT_EQ(task.num_facts(), static_cast<std::size_t>(k + 1));
}

TEST(Grounding, StaticNegativePreconditionAndContradictionPrune) {
  // move also requires (not (blocked ?to)), blocked static.
  ast::Domain d = robot_domain();
  d.predicates.push_back(predicate("blocked", {typed("l", {"location"})}));
  d.actions[0].precondition.children.push_back(c_not(c_atom("blocked", {var("to")})));
  // A schema that requires p and (not p): never applicable.
  d.actions.push_back(action("stay", {typed("r", {"robot"}), typed("l", {"location"})},
                             c_and({c_atom("at", {var("r"), var("l")}),
                                    c_not(c_atom("at", {var("r"), var("l")}))}),
                             e_del("at", {var("r"), var("l")})));
  auto problem = robot_problem({"l1", "l2", "l3"}, {{"l1", "l2"}, {"l1", "l3"}}, "l1", "l3");
  problem.init.push_back(init_atom("blocked", {"l2"}));
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(translate(d, problem));
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  EXPECT_EQ(operator_names(task), (std::vector<std::string>{"move r l1 l3"}));
  EXPECT_EQ(task.num_facts(), 2u);
}


TEST(Grounding, ParameterlessSchemasJoinInAnyReachOrder) {
  // Nullary (already grounded) schemas, as in psr-small: they share one join order, and an
  // operator fires only once all of its preconditions are reached, whichever comes last.
  // `finish` has six fluent preconditions: its list lives outside the inline FactList.
  const auto problem = load_strings(R"(
    (define (domain nullary)
      (:requirements :strips)
      (:predicates (s) (a) (b) (c) (d) (e) (f) (done) (never))
      (:action make-b :parameters () :precondition (and (a) (s)) :effect (b))
      (:action make-c :parameters () :precondition (and (b) (a) (s)) :effect (c))
      (:action make-d :parameters () :precondition (c) :effect (and (d) (not (a))))
      (:action make-e :parameters () :precondition (and (s) (d) (c)) :effect (e))
      (:action make-f :parameters () :precondition (and (e) (b)) :effect (f))
      (:action finish :parameters ()
        :precondition (and (f) (e) (d) (c) (b) (a) (s)) :effect (done))
      (:action dead :parameters () :precondition (and (a) (never)) :effect (done)))
  )",
                                    R"(
    (define (problem p) (:domain nullary) (:init (s) (a)) (:goal (done)))
  )");
  GroundingStatistics stats;
  const GroundingResult grounded_task = ground(problem);
  stats = grounded_task.statistics;
  const GroundTask& task = grounded_task.task.value();
  EXPECT_EQ(operator_names(task),
            (std::vector<std::string>{"finish", "make-b", "make-c", "make-d", "make-e", "make-f"}));
  EXPECT_TRUE(stats.goal_relaxed_reachable);
  EXPECT_EQ(stats.reachable_atoms, 8u);  // all but (never); (s) is static
  ASSERT_EQ(task.operators.size(), 6u);
  auto named = [&](const std::string& name) -> const GroundOperator& {
    return *std::find_if(task.operators.begin(), task.operators.end(),
                         [&](const GroundOperator& op) { return op.name == name; });
  };
  const GroundOperator& finish = named("finish");
  EXPECT_EQ(finish.preconditions,
            (std::vector<FactId>{fact(task, "(a)"), fact(task, "(b)"), fact(task, "(c)"),
                                 fact(task, "(d)"), fact(task, "(e)"), fact(task, "(f)")}));
  EXPECT_EQ(finish.add_effects, (std::vector<FactId>{fact(task, "(done)")}));
  EXPECT_TRUE(sorted_unique(finish.preconditions));
  const GroundOperator& make_d = named("make-d");
  EXPECT_EQ(make_d.delete_effects, (std::vector<FactId>{fact(task, "(a)")}));
}

}  // namespace
}  // namespace lookahead::planner
