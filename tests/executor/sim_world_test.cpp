// The simulation world on the real robot libraries: state estimation from rendered frames
// against the renderer's ground truth, and every scenario end to end (renderer + colour
// detector + localiser, IK safe-zone motions, arm driver on the Dynamixel simulator's pty).
// The scenarios run concurrently: each owns its world, simulator and pty, and most of their
// time is spent waiting for the simulated servos to move.

#include <gtest/gtest.h>

#include <future>
#include <limits>

#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/scenario_runner.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/sim_world.hpp"
#endif

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM

TEST(SimWorld, StateEstimationMatchesGroundTruth) {
  const Scenario scenario = make_scenario("basic", 11);
  TableWorld world = build_world(scenario);
  SimWorldOptions options;
  options.data_dir = LOOKAHEAD_SOURCE_DIR;
  SimWorld sim(world, options);
  const Observation observation = sim.observe();
  EXPECT_GT(observation.detection_seconds, 0.0);
  EXPECT_GT(observation.localisation_seconds, 0.0);
  // Every fruit and the basket found once, each within 2.5 cm of its true centre (x, y).
  const std::size_t expected = world.table().size() + 1;
  EXPECT_EQ(observation.objects.size(), expected);
  for (const auto& truth : sim.last_truth().objects) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& seen : observation.objects) {
      if (seen.object_class == truth.object_class) {
        best = std::min(best, planar_distance(seen.position, truth.centre));
      }
    }
    EXPECT_LT(best, 0.025) << truth.object_class << " at (" << truth.centre.x << ", "
                           << truth.centre.y << ")";
  }
  // The binding turns the frame into the symbolic state: every fruit on the table.
  TableStackBinding binding(load_table_stack_config(
      std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/fruit-stacking.json",
      LOOKAHEAD_SOURCE_DIR));
  const Estimate estimate = binding.estimate(observation);
  int on_table = 0;
  for (const auto& atom : estimate.state) on_table += atom.predicate == "on-table" ? 1 : 0;
  EXPECT_EQ(on_table, static_cast<int>(world.table().size()));
  EXPECT_EQ(estimate.state.count(Atom{"empty", {"basket1"}}), 1u);
}

TEST(SimWorld, EveryScenarioEndToEnd) {
  std::vector<std::future<ScenarioRunResult>> runs;
  const std::vector<std::string> names = scenario_names();
  for (const auto& name : names) {
    runs.push_back(std::async(std::launch::async, [name] {
      ScenarioRunOptions options;
      options.scenario = name;
      options.seed = 3;
      options.world = WorldKind::simulation;
      options.data_dir = LOOKAHEAD_SOURCE_DIR;
      return run_scenario(options);
    }));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ScenarioRunResult r = runs[i].get();
    const ScenarioExpectation& expected = r.scenario.expected;
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(r.run.status, expected.status) << r.run.reason;
    // Exact replan counts are asserted on the fake world; here sensor noise (a fruit missed
    // in one frame, a grasp point off by a few centimetres) can add a replan, never remove one.
    if (expected.replans) {
      EXPECT_GE(r.run.replans, *expected.replans) << r.run.reason;
    }
    if (expected.status == RunStatus::goal_reached) {
      EXPECT_TRUE(r.world.ok()) << describe(r.world);
    }
    if (expected.status == RunStatus::objects_unreachable) {
      ASSERT_EQ(r.run.excluded.size(), 1u);
      EXPECT_NE(r.run.reason.find(r.run.excluded[0].name), std::string::npos);
      EXPECT_EQ(r.world.table.size(), 1u) << describe(r.world);
      EXPECT_TRUE(r.world.bananas_below_apples) << describe(r.world);
    }
    if (expected.status == RunStatus::no_plan) {
      EXPECT_NE(r.run.reason.find("no plan exists"), std::string::npos) << r.run.reason;
    }
    // Perception was really used: every step has detection and localisation times.
    for (const auto& step : r.run.steps) {
      EXPECT_GT(step.times.detection, 0.0);
      EXPECT_GT(step.times.localisation, 0.0);
    }
  }
}

// The IK searches are bounded by restarts, not by the clock: the same scenario and seed give
// the same run step by step (the same actions, grasp points, outcomes and their messages, IK
// residuals included), even with two runs competing for the processor; and the out-of-reach
// fruit is found out of reach by the search, not by a budget running out.
TEST(SimWorld, RunsDoNotDependOnMachineSpeed) {
  auto one = [] {
    ScenarioRunOptions options;
    options.scenario = "unreachable";
    options.seed = 5;
    options.world = WorldKind::simulation;
    options.data_dir = LOOKAHEAD_SOURCE_DIR;
    return run_scenario(options);
  };
  auto first = std::async(std::launch::async, one), second = std::async(std::launch::async, one);
  const ScenarioRunResult a = first.get(), b = second.get();
  EXPECT_EQ(a.run.status, RunStatus::objects_unreachable) << a.run.reason;
  ASSERT_EQ(a.run.steps.size(), b.run.steps.size());
  for (std::size_t i = 0; i < a.run.steps.size(); ++i) {
    const StepRecord &x = a.run.steps[i], &y = b.run.steps[i];
    SCOPED_TRACE(i);
    EXPECT_EQ(to_string(x.action), to_string(y.action));
    EXPECT_EQ(x.skill.from.x, y.skill.from.x);
    EXPECT_EQ(x.skill.from.y, y.skill.from.y);
    EXPECT_EQ(x.outcome.status, y.outcome.status);
    EXPECT_EQ(x.outcome.message, y.outcome.message);
  }
  EXPECT_EQ(a.run.reason, b.run.reason);
}

#else

TEST(SimWorld, NotInThisBuild) {
  EXPECT_FALSE(simulation_available());
}

#endif

}  // namespace
}  // namespace lookahead::executor
