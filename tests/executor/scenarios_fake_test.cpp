// Every scripted scenario end to end on the fake world (ground-truth perception, instant
// motion) through the real planner library: the final world state, the number of replans
// where the scenario determines it, and the failure reasons.

#include <gtest/gtest.h>

#include <algorithm>

#include "lookahead/executor/planning/scenario_runner.hpp"

namespace lookahead::executor {
namespace {

ScenarioRunResult run_fake(const std::string& name, std::uint32_t seed) {
  ScenarioRunOptions options;
  options.scenario = name;
  options.seed = seed;
  options.world = WorldKind::fake;
  options.data_dir = LOOKAHEAD_SOURCE_DIR;
  return run_scenario(options);
}

class FakeScenario : public ::testing::TestWithParam<std::tuple<std::string, std::uint32_t>> {};

TEST_P(FakeScenario, EndsAsExpected) {
  const auto& [name, seed] = GetParam();
  const ScenarioRunResult r = run_fake(name, seed);
  const ScenarioExpectation& expected = r.scenario.expected;
  EXPECT_EQ(r.run.status, expected.status) << r.run.reason;
  if (expected.replans) {
    EXPECT_EQ(r.run.replans, *expected.replans) << r.run.reason;
  }
  if (expected.max_replans) {
    EXPECT_LE(r.run.replans, *expected.max_replans) << r.run.reason;
  }
  if (expected.status == RunStatus::goal_reached) {
    EXPECT_TRUE(r.world.ok()) << describe(r.world);
    EXPECT_EQ(r.world.basket.size(), r.belief.size());
  }
  if (expected.status == RunStatus::objects_unreachable) {
    ASSERT_EQ(r.run.excluded.size(), static_cast<std::size_t>(expected.unreachable_objects));
    EXPECT_NE(r.run.reason.find(r.run.excluded[0].name), std::string::npos) << r.run.reason;
    EXPECT_NE(r.run.excluded[0].reason.find("out of reach"), std::string::npos);
    // Everything else is stacked correctly; only the unreachable fruit remains.
    EXPECT_EQ(r.world.table.size(), 1u) << describe(r.world);
    EXPECT_TRUE(r.world.bananas_below_apples) << describe(r.world);
    EXPECT_EQ(exit_code(r.run.status), 11);
  }
  if (expected.status == RunStatus::no_plan) {
    EXPECT_NE(r.run.reason.find("no plan exists"), std::string::npos) << r.run.reason;
    EXPECT_EQ(r.run.actions, 0);
    EXPECT_GE(exit_code(r.run.status), 10);
    EXPECT_LE(exit_code(r.run.status), 19);
  }
}

std::vector<std::tuple<std::string, std::uint32_t>> all_cases() {
  std::vector<std::tuple<std::string, std::uint32_t>> cases;
  for (const auto& name : scenario_names()) {
    for (std::uint32_t seed : {1u, 2u, 3u, 17u, 123u}) cases.emplace_back(name, seed);
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllScenarios, FakeScenario, ::testing::ValuesIn(all_cases()),
                         [](const auto& param_info) {
                           std::string name = std::get<0>(param_info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + "_seed" + std::to_string(std::get<1>(param_info.param));
                         });

TEST(FakeScenarioDetails, MovedFruitKeepsItsNameAndThePlan) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const ScenarioRunResult r = run_fake("moved", seed);
    ASSERT_EQ(r.run.status, RunStatus::goal_reached) << r.run.reason;
    EXPECT_EQ(r.run.plans, 1);
    EXPECT_EQ(r.run.replans, 0);
    EXPECT_EQ(r.run.failed_actions, 0);  // the arm went to the new position
    ASSERT_EQ(r.events.size(), 1u);
    const bool moved_seen = std::any_of(r.run.steps.begin(), r.run.steps.end(),
                                        [](const auto& s) { return !s.estimate.moved.empty(); });
    EXPECT_TRUE(moved_seen) << "seed " << seed;
  }
}

TEST(FakeScenarioDetails, BananaAfterApplesTakesTheApplesOut) {
  const ScenarioRunResult r = run_fake("banana-after-apples", 5);
  ASSERT_EQ(r.run.status, RunStatus::goal_reached) << r.run.reason;
  ASSERT_FALSE(r.world.basket.empty());
  EXPECT_EQ(r.world.basket.front().rfind("banana", 0), 0u) << describe(r.world);
  int removals = 0;
  for (const auto& step : r.run.steps) {
    if (step.acted && step.action.name.rfind("remove", 0) == 0) ++removals;
  }
  const int apples = static_cast<int>(r.scenario.fruit.size());
  EXPECT_GE(removals, apples);  // every apple out (LIFO) and back in
  EXPECT_GE(r.run.actions, apples + 2 * apples + 1);
}

TEST(FakeScenarioDetails, SlipFailsOnceThenSucceeds) {
  const ScenarioRunResult r = run_fake("slip", 4);
  ASSERT_EQ(r.run.status, RunStatus::goal_reached) << r.run.reason;
  EXPECT_EQ(r.run.failed_actions, 1);
  const auto failed = std::find_if(r.run.steps.begin(), r.run.steps.end(),
                                   [](const auto& s) { return s.acted && !s.outcome.ok(); });
  ASSERT_NE(failed, r.run.steps.end());
  EXPECT_EQ(failed->outcome.status, SkillStatus::grasp_failed);
  const auto next = failed + 1;
  ASSERT_NE(next, r.run.steps.end());
  EXPECT_TRUE(next->replanned);
  EXPECT_NE(next->replan_reason.find("action failed"), std::string::npos);
}

TEST(FakeScenarioDetails, AddedAndOccludedFruitTriggerOneReplanEach) {
  for (const char* name : {"added", "occluded", "removed"}) {
    const ScenarioRunResult r = run_fake(name, 9);
    ASSERT_EQ(r.run.status, RunStatus::goal_reached) << name << ": " << r.run.reason;
    EXPECT_EQ(r.run.replans, 1) << name;
    const auto replan = std::find_if(r.run.steps.begin() + 1, r.run.steps.end(),
                                     [](const auto& s) { return s.replanned; });
    ASSERT_NE(replan, r.run.steps.end());
    EXPECT_TRUE(replan->goal_changed) << name;
    EXPECT_TRUE(std::string(name) == "removed" ? !replan->estimate.disappeared.empty()
                                               : !replan->estimate.appeared.empty());
  }
}

TEST(FakeScenarioDetails, EverySearchAndHeuristicRunsBasic) {
  const std::vector<std::pair<planner::SearchAlgorithm, planner::HeuristicKind>> configs = {
      {planner::SearchAlgorithm::BreadthFirst, planner::HeuristicKind::Blind},
      {planner::SearchAlgorithm::AStar, planner::HeuristicKind::LmCut},
      {planner::SearchAlgorithm::AStar, planner::HeuristicKind::HMax},
      {planner::SearchAlgorithm::EagerGreedy, planner::HeuristicKind::HAdd},
      {planner::SearchAlgorithm::WeightedAStar, planner::HeuristicKind::FF},
      {planner::SearchAlgorithm::EnforcedHillClimbing, planner::HeuristicKind::FF},
  };
  for (const auto& [algorithm, heuristic] : configs) {
    ScenarioRunOptions options;
    options.scenario = "banana-after-apples";
    options.seed = 2;
    options.world = WorldKind::fake;
    options.data_dir = LOOKAHEAD_SOURCE_DIR;
    options.search.algorithm = algorithm;
    options.search.heuristic = heuristic;
    const ScenarioRunResult r = run_scenario(options);
    EXPECT_EQ(r.run.status, RunStatus::goal_reached)
        << planner::to_string(algorithm) << " " << planner::to_string(heuristic) << ": "
        << r.run.reason;
    EXPECT_TRUE(r.world.ok());
  }
}

TEST(FakeScenarioDetails, UnknownScenarioIsAnError) {
  EXPECT_THROW(run_fake("juggling", 1), std::invalid_argument);
}

}  // namespace
}  // namespace lookahead::executor
