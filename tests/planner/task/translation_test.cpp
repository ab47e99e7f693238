// AST -> lifted task: types (with either and subtypes), constants, costs, and the refusal
// of unsupported constructs at their location.

#include <gtest/gtest.h>

#include <algorithm>

#include "ast_builders.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

using namespace testing;

std::vector<std::string> object_names(const LiftedTask& task, const std::vector<ObjectId>& ids) {
  std::vector<std::string> names;
  for (auto id : ids) names.push_back(task.objects[id].name);
  std::sort(names.begin(), names.end());
  return names;
}

// types: vehicle - object; truck airplane - vehicle; place; city. constant hq - place.
ast::Domain typed_domain() {
  ast::Domain d;
  d.name = "typed";
  d.types = {type("vehicle", {"object"}), type("truck", {"vehicle"}),
             type("airplane", {"vehicle"}), type("place", {"object"}), type("city", {"object"})};
  d.constants = {typed("hq", {"place"})};
  d.predicates = {predicate("parked", {typed("v", {"vehicle"})}),
                  predicate("marked", {typed("x")})};
  d.actions.push_back(action("park", {typed("v", {"vehicle"})}, c_and({}),
                             e_add("parked", {var("v")})));
  d.actions.push_back(action("mark", {typed("x", {"truck", "place"})}, c_and({}),
                             e_add("marked", {var("x")})));
  d.actions.push_back(action("mark-hq", {}, c_and({}), e_add("marked", {obj("hq")})));
  return d;
}

ast::Problem typed_problem() {
  ast::Problem p;
  p.name = "typed-1";
  p.domain_name = "typed";
  p.objects = {typed("t1", {"truck"}), typed("a1", {"airplane"}), typed("p1", {"place"}),
               typed("c1", {"city"})};
  p.goal = c_and({c_atom("marked", {obj("hq")})});
  return p;
}

TEST(Translation, TypeHierarchyAndEither) {
  const LiftedTask task = translate(typed_domain(), typed_problem());
  ASSERT_EQ(task.types[0].name, "object");
  EXPECT_EQ(object_names(task, task.types[task.find_type("vehicle")].objects),
            (std::vector<std::string>{"a1", "t1"}));
  EXPECT_EQ(object_names(task, task.types[task.find_type("place")].objects),
            (std::vector<std::string>{"hq", "p1"}));
  EXPECT_EQ(task.types[0].objects.size(), 5u);  // every object is an object
  const auto& park = task.schemas[task.find_schema("park")];
  EXPECT_EQ(object_names(task, park.parameters[0].objects), (std::vector<std::string>{"a1", "t1"}));
  // (either truck place): t1, and the place objects including the constant.
  const auto& mark = task.schemas[task.find_schema("mark")];
  EXPECT_EQ(object_names(task, mark.parameters[0].objects),
            (std::vector<std::string>{"hq", "p1", "t1"}));
  EXPECT_TRUE(task.objects[task.find_object("hq")].is_constant);
  EXPECT_FALSE(task.objects[task.find_object("t1")].is_constant);
  // Constants inside an action are objects.
  const auto& mark_hq = task.schemas[task.find_schema("mark-hq")];
  ASSERT_EQ(mark_hq.add_effects.size(), 1u);
  EXPECT_EQ(mark_hq.add_effects[0].arguments[0].kind, LiftedTerm::Kind::Object);
  EXPECT_EQ(mark_hq.add_effects[0].arguments[0].index, task.find_object("hq"));
}

TEST(Translation, GroundsTypedParametersOnly) {
  GroundingStatistics stats;
  const GroundingResult grounded_ground_task = ground(translate(typed_domain(), typed_problem()));
  stats = grounded_ground_task.statistics;
  const GroundTask &ground_task = grounded_ground_task.task.value();
  std::vector<std::string> names;
  for (const auto& op : ground_task.operators) names.push_back(op.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"mark hq", "mark p1", "mark t1", "mark-hq",
                                             "park a1", "park t1"}));
  EXPECT_TRUE(stats.goal_relaxed_reachable);
  EXPECT_EQ(stats.lifted_actions, 3u);
}

TEST(Translation, UndefinedTypeIsLocated) {
  auto problem = typed_problem();
  problem.objects.push_back(ast::TypedName{"x", {"spaceship"}, at(4, 9)});
  try {
    translate(typed_domain(), problem);
    FAIL() << "expected a ParseError";
  } catch (const grammar::ParseError& error) {
    EXPECT_EQ(error.first().location.line, 4u);
    EXPECT_EQ(error.first().location.column, 9u);
    EXPECT_NE(error.first().message.find("spaceship"), std::string::npos);
  }
}

// move with costs from a function (road-length ?from ?to) plus a constant.
ast::Domain cost_domain() {
  ast::Domain d = robot_domain();
  d.functions = {ast::FunctionDeclaration{"total-cost", {}, "number", {}},
                 ast::FunctionDeclaration{
                     "road-length", {typed("a", {"location"}), typed("b", {"location"})}, "number", {}}};
  auto& effect = d.actions[0].effect;
  effect.children.push_back(e_cost("road-length", {var("from"), var("to")}));
  effect.children.push_back(e_cost(2));
  return d;
}

TEST(Translation, ActionCostsFromFunctionsAndConstants) {
  auto problem = robot_problem({"l1", "l2"}, {{"l1", "l2"}, {"l2", "l1"}}, "l1", "l2");
  problem.init.push_back(init_value("total-cost", {}, 0));
  problem.init.push_back(init_value("road-length", {"l1", "l2"}, 5));
  problem.init.push_back(init_value("road-length", {"l2", "l1"}, 7));
  problem.metric.push_back(minimize_total_cost());
  const GroundTask task = ground(translate(cost_domain(), problem)).task.value();
  EXPECT_TRUE(task.has_action_costs);
  ASSERT_EQ(task.operators.size(), 2u);
  for (const auto& op : task.operators) {
    if (op.name == "move r l1 l2") {
      EXPECT_EQ(op.cost, 7);
    } else {
      EXPECT_EQ(op.name, "move r l2 l1");
      EXPECT_EQ(op.cost, 9);
    }
  }
  // Without the metric the costs are ignored: unit cost.
  problem.metric.clear();
  const GroundTask unit = ground(translate(cost_domain(), problem)).task.value();
  EXPECT_FALSE(unit.has_action_costs);
  for (const auto& op : unit.operators) EXPECT_EQ(op.cost, 1);
}

TEST(Translation, MissingOrNegativeCostValueIsAnError) {
  auto problem = robot_problem({"l1", "l2"}, {{"l1", "l2"}}, "l1", "l2");
  problem.metric.push_back(minimize_total_cost());
  EXPECT_THROW(ground(translate(cost_domain(), problem)), grammar::ParseError);
  problem.init.push_back(init_value("road-length", {"l1", "l2"}, -3));
  try {
    ground(translate(cost_domain(), problem));
    FAIL() << "expected a ParseError";
  } catch (const grammar::ParseError& error) {
    EXPECT_NE(error.first().message.find("non-negative integer"), std::string::npos);
  }
  auto domain = robot_domain();
  domain.actions[0].effect.children.push_back(e_cost(1.5));
  EXPECT_THROW(translate(domain, problem), grammar::ParseError);
}

void expect_unsupported(const ast::Domain& domain, const ast::Problem& problem,
                        const std::string& construct, std::uint32_t line, std::uint32_t column) {
  try {
    translate(domain, problem);
    FAIL() << "expected 'not supported: " << construct << "'";
  } catch (const grammar::ParseError& error) {
    EXPECT_EQ(error.first().message, "not supported: " + construct);
    EXPECT_EQ(error.first().location.line, line);
    EXPECT_EQ(error.first().location.column, column);
    EXPECT_EQ(error.first().severity, grammar::Severity::Error);
  }
}

TEST(Translation, TooWideConditionsBecomeDerivedPredicates) {
  // A disjunction under a universal over 7 locations is 2^7 disjuncts: beyond kMaxDisjuncts,
  // so made linear with a derived predicate.
  std::vector<std::string> locations;
  for (int i = 0; i < 7; ++i) locations.push_back("l" + std::to_string(i));
  const auto problem = robot_problem(locations, {{"l0", "l1"}}, "l0", "l1");
  auto domain = robot_domain();
  auto wide = c_kind(ast::Condition::Kind::Forall,
                     {c_kind(ast::Condition::Kind::Or,
                             {c_atom("adjacent", {var("from"), var("y")}),
                              c_atom("adjacent", {var("y"), var("from")})},
                             at(10, 9))},
                     at(10, 7));
  wide.variables = {typed("y", {"location"})};
  // In a precondition it becomes a derived predicate (translate_axiomatise.cpp).
  domain.actions[0].precondition.children.push_back(wide);
  const LiftedTask lifted = translate(domain, problem);
  EXPECT_FALSE(lifted.axioms.empty());
  // So does a goal that is too wide (2^7 disjuncts): its universal becomes the negation of
  // a derived atom.
  auto goal_problem = problem;
  goal_problem.goal = wide;
  goal_problem.goal.children[0].children = {c_atom("adjacent", {obj("l0"), var("y")}),
                                            c_atom("adjacent", {var("y"), obj("l0")})};
  const LiftedTask goal_task = translate(robot_domain(), goal_problem);
  ASSERT_EQ(goal_task.goal.negative.size(), 1u);
  EXPECT_TRUE(goal_task.predicates[goal_task.goal.negative[0].predicate].derived);
}

TEST(Translation, UnsupportedEffectsAndMetricsAreLocated) {
  const auto problem = robot_problem({"l1", "l2"}, {{"l1", "l2"}}, "l1", "l2");
  auto conditional_cost = robot_domain();
  ast::Effect conditional;
  conditional.kind = ast::Effect::Kind::When;
  conditional.condition = {c_atom("at", {var("r"), var("to")})};
  conditional.children = {e_cost(2)};
  conditional.children[0].location = at(21, 6);
  conditional_cost.actions[0].effect.children.push_back(conditional);
  expect_unsupported(conditional_cost, problem, "conditional action cost", 21, 6);

  auto numeric = robot_domain();
  ast::Effect fuel;
  fuel.kind = ast::Effect::Kind::Increase;
  fuel.function = atom("fuel-used", {});
  fuel.location = at(22, 8);
  numeric.actions[0].effect.children.push_back(fuel);
  expect_unsupported(numeric, problem, "numeric effect on (fuel-used)", 22, 8);

  auto maximize = problem;
  ast::Metric metric = minimize_total_cost();
  metric.direction = ast::Metric::Direction::Maximize;
  metric.location = at(9, 3);
  maximize.metric.push_back(metric);
  expect_unsupported(robot_domain(), maximize, "maximize", 9, 3);

}

}  // namespace
}  // namespace lookahead::planner
