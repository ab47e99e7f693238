// Conditional effects in the ground task: successor generation (conditions read in the old
// state, deletes before adds), the relaxation heuristics over them, and the heuristics
// that refuse them.

#include <gtest/gtest.h>

#include <stdexcept>

#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state.hpp"
#include "lookahead/planner/search/successor_generator.hpp"
#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using testing::TaskBuilder;

GroundConditionalEffect when(TaskBuilder& b, const std::vector<std::string>& conditions,
                             const std::vector<std::string>& add,
                             const std::vector<std::string>& del,
                             const std::vector<std::string>& negative = {}) {
  GroundConditionalEffect effect;
  effect.conditions = b.facts(conditions);
  effect.negative_conditions = b.facts(negative);
  effect.add_effects = b.facts(add);
  effect.delete_effects = b.facts(del);
  return effect;
}

// Applies operator 0 of `task` to the state holding exactly `facts`; the facts true after.
std::vector<std::string> after(const GroundTask& task, const std::vector<std::string>& facts) {
  FactState state(fact_words(task));
  for (const auto& name : facts) {
    for (FactId f = 0; f < task.num_facts(); ++f) {
      if (task.fact_names[f] == name) state.set(f);
    }
  }
  OperatorEffects(task).apply(0, state.bits());
  std::vector<std::string> result;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    if (state.test(f)) result.push_back(task.fact_names[f]);
  }
  return result;
}

TEST(ConditionalEffects, ConditionsAreReadInTheOldState) {
  TaskBuilder b;
  b.facts({"a", "b", "c", "d"});
  b.op("o", {}, {}, {});
  GroundTask task = b.build();
  // a -> (b, not a); b -> c; (not a) -> d: evaluated together on the state before.
  task.operators[0].conditional_effects = {when(b, {"a"}, {"b"}, {"a"}), when(b, {"b"}, {"c"}, {}),
                                           when(b, {}, {"d"}, {}, {"a"})};
  task.fact_names = b.build().fact_names;
  EXPECT_EQ(after(task, {"a"}), (std::vector<std::string>{"b"}));
  EXPECT_EQ(after(task, {"a", "b"}), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(after(task, {"b"}), (std::vector<std::string>{"b", "c", "d"}));
  EXPECT_EQ(after(task, {}), (std::vector<std::string>{"d"}));
}

TEST(ConditionalEffects, DeletesComeBeforeAddsWhateverTheirSource) {
  TaskBuilder b;
  b.op("o", {}, {"x"}, {"y"});
  GroundTask task = b.build();
  // The operator adds x and deletes y; an effect deletes x and adds y when z holds, another
  // deletes w and adds w when w holds.
  task.operators[0].conditional_effects = {when(b, {"z"}, {"y"}, {"x"}), when(b, {"w"}, {"w"}, {"w"})};
  task.fact_names = b.build().fact_names;
  EXPECT_EQ(after(task, {"y"}), (std::vector<std::string>{"x"}));
  EXPECT_EQ(after(task, {"z"}), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(after(task, {"w"}), (std::vector<std::string>{"x", "w"}));
}

// A switch that only works when the power is on: light needs `toggle` under `power`.
GroundTask light_task() {
  TaskBuilder b;
  b.op("power-on", {}, {"power"}, {});
  b.op("toggle", {}, {}, {});
  b.op("wait", {"dark"}, {"bored"}, {});
  b.init({"dark"}).goal({"light"});
  GroundTask task = b.build();
  task.operators[1].conditional_effects = {when(b, {"power"}, {"light"}, {"dark"})};
  task.fact_names = b.build().fact_names;
  return task;
}

TEST(ConditionalEffects, RelaxationHeuristicsJoinTheEffectConditionToThePreconditions) {
  const GroundTask task = light_task();
  const FactState start = FactState::initial(task);
  EXPECT_EQ(make_heuristic(HeuristicKind::HMax, task)->evaluate(start.view()), 2);
  EXPECT_EQ(make_heuristic(HeuristicKind::HAdd, task)->evaluate(start.view()), 2);
  EXPECT_EQ(make_heuristic(HeuristicKind::GoalCount, task)->evaluate(start.view()), 1);
  auto ff = make_heuristic(HeuristicKind::FF, task);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(ff->evaluate(start.view(), &preferred), 2);
  // Only power-on is applicable in the relaxed plan's first layer (toggle needs power there).
  EXPECT_EQ(preferred, (std::vector<OperatorId>{0}));
  FactState powered = start;
  powered.set(0);  // power
  preferred.clear();
  EXPECT_EQ(ff->evaluate(powered.view(), &preferred), 1);
  EXPECT_EQ(preferred, (std::vector<OperatorId>{1}));  // toggle, named by its task id
}

TEST(ConditionalEffects, SearchFindsPlansThroughConditionalEffects) {
  const GroundTask task = light_task();
  for (auto [algorithm, heuristic] :
       {std::pair{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind},
        std::pair{SearchAlgorithm::AStar, HeuristicKind::HMax},
        std::pair{SearchAlgorithm::LazyGreedy, HeuristicKind::FF},
        std::pair{SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::HAdd}}) {
    SearchOptions options;
    options.algorithm = algorithm;
    options.heuristic = heuristic;
    options.preferred_operators = heuristic == HeuristicKind::FF;
    const SearchResult result = search(task, options);
    ASSERT_EQ(result.status, SearchStatus::Solved) << to_string(algorithm);
    EXPECT_EQ(result.plan, (std::vector<OperatorId>{0, 1})) << to_string(algorithm);
  }
}

TEST(ConditionalEffects, LmCutRefusesThemLamaTakesThem) {
  const GroundTask task = light_task();
  EXPECT_THROW(make_heuristic(HeuristicKind::LmCut, task), std::invalid_argument);
  SearchOptions options;
  options.algorithm = SearchAlgorithm::AStar;
  options.heuristic = HeuristicKind::LmCut;
  EXPECT_NE(unsupported_configuration(task, options).find("lmcut"), std::string::npos);
  EXPECT_THROW(search(task, options), std::invalid_argument);
  // Without conditional effects nothing is refused.
  GroundTask strips = task;
  strips.operators[1].conditional_effects.clear();
  EXPECT_EQ(unsupported_configuration(strips, options), "");
  // LAMA's landmarks come from the relaxation's STRIPS view: power-on, then toggle.
  for (auto algorithm : {SearchAlgorithm::LamaFirst, SearchAlgorithm::LamaWeightedAStar}) {
    options.algorithm = algorithm;
    options.weight = 1.0;
    EXPECT_EQ(unsupported_configuration(task, options), "");
    const SearchResult r = search(task, options);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(r.plan, (std::vector<OperatorId>{0, 1})) << to_string(algorithm);
    EXPECT_EQ(r.cost, 2);
  }
}

}  // namespace
}  // namespace lookahead::planner
