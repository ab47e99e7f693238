// Recovery after failed grasps: the loop looks again before every retry, a retry never
// repeats the failed pose, and an object that keeps failing is left out with the reason while
// the others are stacked.

#include <gtest/gtest.h>

#include <set>

#include "lookahead/executor/core/fake_world.hpp"
#include "lookahead/executor/core/scenario.hpp"
#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"

namespace lookahead::executor {
namespace {

TableStackBinding fruit_binding() {
  return TableStackBinding(load_table_stack_config(
      std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/fruit-stacking.json", LOOKAHEAD_SOURCE_DIR));
}

// Counts observations, so that tests can check that each retry was preceded by one.
class CountingCamera : public ObservationSource {
 public:
  explicit CountingCamera(ObservationSource& inner) : inner_(inner) {}
  Observation observe() override {
    ++observations;
    return inner_.observe();
  }
  int observations = 0;

 private:
  ObservationSource& inner_;
};

// A gripper that never holds `object_class` fruit: every grasp of one closes empty.
class SlipperyArm : public SkillExecutor {
 public:
  SlipperyArm(SkillExecutor& inner, std::string object_class)
      : inner_(inner), object_class_(std::move(object_class)) {}
  SkillOutcome execute(const SkillCall& call) override {
    calls.push_back(call);
    if (call.object_class == object_class_ && call.from_container.empty()) {
      SkillOutcome outcome;
      outcome.status = SkillStatus::grasp_failed;
      outcome.message = "gripper closed empty";
      return outcome;
    }
    return inner_.execute(call);
  }
  std::vector<SkillCall> calls;

 private:
  SkillExecutor& inner_;
  std::string object_class_;
};

TEST(Recovery, SlipThenMovedFruitEndsAtTheGoal) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario scenario = make_scenario("slip", seed);
    TableWorld world = build_world(scenario);
    // Right after the slipped grasp, a person moves a fruit (possibly the one that slipped).
    const int slip_action = scenario.disturbances.at(0).after_action;
    world.add_disturbance(Disturbance{Disturbance::Kind::move, slip_action, "", {}, false});
    FakeWorld fake(world, FakeWorldOptions{});
    CountingCamera camera(fake);
    TableStackBinding binding = fruit_binding();
    LibraryPlanner planner(binding.domain_path());
    const RunResult r = run_lookahead(binding, planner, camera, fake);
    ASSERT_EQ(r.status, RunStatus::goal_reached) << r.reason;
    EXPECT_TRUE(check_fruit_goal(world).ok()) << describe(check_fruit_goal(world));
    EXPECT_EQ(r.failed_actions, 1);
    // The step after the failure observed again and replanned because of it.
    for (std::size_t i = 0; i + 1 < r.steps.size(); ++i) {
      if (!r.steps[i].acted || r.steps[i].outcome.ok()) continue;
      EXPECT_TRUE(r.steps[i + 1].replanned);
      EXPECT_NE(r.steps[i + 1].replan_reason.find("action failed"), std::string::npos);
    }
    EXPECT_EQ(camera.observations, static_cast<int>(r.steps.size()));
  }
}

TEST(Recovery, RetriesMoveThePoseThenTheObjectIsLeftOutNamed) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    Scenario scenario = make_scenario("basic", seed);
    bool has_apple = false, has_banana = false;
    for (const auto& f : scenario.fruit) (f.object_class == "apple" ? has_apple : has_banana) = true;
    if (!has_apple || !has_banana) continue;
    TableWorld world = build_world(scenario);
    FakeWorld fake(world, FakeWorldOptions{});
    SlipperyArm arm(fake, "apple");  // apples can never be held; bananas can
    TableStackBinding binding = fruit_binding();
    LibraryPlanner planner(binding.domain_path());
    RunOptions options;
    const RunResult r = run_lookahead(binding, planner, fake, arm, options);
    // Every apple failed max_attempts_per_action times, each time at a new pose.
    std::map<std::string, std::vector<Point3>> poses;
    for (const auto& call : arm.calls) {
      if (call.object_class == "apple") poses[call.object].push_back(call.from);
    }
    ASSERT_FALSE(poses.empty());
    for (const auto& [object, tried] : poses) {
      EXPECT_EQ(tried.size(), std::size_t(options.max_attempts_per_action)) << object;
      for (std::size_t i = 0; i < tried.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_GE(planar_distance(tried[i], tried[j]), 0.0099) << object << " " << tried[i].x << "," << tried[i].y << " vs " << tried[j].x << "," << tried[j].y;
        }
      }
      EXPECT_NE(r.reason.find(object), std::string::npos) << r.reason;
    }
    EXPECT_EQ(r.status, RunStatus::action_failed) << r.reason;
    EXPECT_EQ(exit_code(r.status), 12);
    EXPECT_NE(r.reason.find("grasp failed 3 times"), std::string::npos) << r.reason;
    // The bananas went on: all of them are in the basket.
    for (const auto& fruit : world.table()) EXPECT_EQ(fruit.object_class, "apple");
    EXPECT_FALSE(world.basket_stack().empty());
  }
}

// An arm that finds no motion for any take-out from the basket (as when the IK search of the
// safe-zone motion runs out on a slow machine).
class NoTakeOutArm : public SkillExecutor {
 public:
  explicit NoTakeOutArm(SkillExecutor& inner) : inner_(inner) {}
  SkillOutcome execute(const SkillCall& call) override {
    if (call.from_container.empty()) return inner_.execute(call);
    taken_out.push_back(call.object);
    SkillOutcome outcome;
    outcome.status = SkillStatus::unreachable;
    outcome.message = "no safe-zone motion reaches the basket";
    return outcome;
  }
  std::vector<std::string> taken_out;

 private:
  SkillExecutor& inner_;
};

// Every name the estimate's state and goal use is a declared object.
void expect_declared(const Estimate& estimate, int step) {
  std::set<std::string> declared;
  for (const auto& object : estimate.objects) declared.insert(object.name);
  for (const auto* atoms : {&estimate.goal}) {
    for (const Atom& atom : *atoms) {
      for (const auto& argument : atom.arguments) EXPECT_TRUE(declared.count(argument)) << argument << " step " << step;
    }
  }
  for (const Atom& atom : estimate.state) {
    for (const auto& argument : atom.arguments) EXPECT_TRUE(declared.count(argument)) << argument << " step " << step;
  }
}

// Regression: an apple in the basket that could not be taken out was left out of the problem
// while the basket's stack still named it, so the replanned problem used an undeclared object
// (exit 40, "undefined object or constant 'apple2'"). It cannot leave the problem: the run
// ends naming it as out of reach.
TEST(Recovery, UnreachableObjectInTheBasketIsNamedNotLeftOut) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario scenario = make_scenario("banana-after-apples", seed);
    TableWorld world = build_world(scenario);
    FakeWorld fake(world, FakeWorldOptions{});
    NoTakeOutArm arm(fake);
    TableStackBinding binding = fruit_binding();
    LibraryPlanner planner(binding.domain_path());
    const RunResult r = run_lookahead(binding, planner, fake, arm);
    for (const StepRecord& step : r.steps) expect_declared(step.estimate, step.step);
    ASSERT_FALSE(arm.taken_out.empty());
    EXPECT_EQ(r.status, RunStatus::objects_unreachable) << r.reason;
    EXPECT_EQ(exit_code(r.status), 11);
    EXPECT_EQ(arm.taken_out.size(), 2u);  // looked again once, then gave up
    EXPECT_EQ(arm.taken_out[0], arm.taken_out[1]);
    EXPECT_NE(r.reason.find(arm.taken_out.back() + ": out of reach"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("the binding cannot leave it out"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.excluded.empty());
  }
}

}  // namespace
}  // namespace lookahead::executor
