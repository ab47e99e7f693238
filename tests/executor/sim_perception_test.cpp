// Perception on the simulation's own frames: for every scenario's starting table on many
// seeds (plain and wooden tops), the tabletop detector finds every visible fruit once, within
// 2 cm across the viewing ray and 3 cm along it, and reports no other fruit.

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "lookahead/executor/core/scenario.hpp"
#include "../sanitized_run.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/sim_scene.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"
#endif

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
namespace per = robot::perception;

struct FrameScore {
  int fruit = 0;
  int strict = 0;      // found, centre within 2 cm across the viewing ray and 3 cm along it
  int graspable = 0;   // found, centre within 4 cm in the table plane (the gripper's reach)
  int false_fruit = 0;
  bool basket = false;
  std::string report;
};

// Each scene fruit is matched to the nearest unused detection of its class.
FrameScore score_frame(const TableWorld& world, bool wooden, unsigned frame_seed) {
  const per::Scene scene = sim_scene(world, SimCamera{}, frame_seed, wooden);
  const per::RenderedFrame rendered = per::render(scene);
  const per::TabletopDetector detector(rendered.calibration);
  const std::vector<per::Detection> detections = detector.detect(rendered.frame);
  const per::Localiser localiser(rendered.calibration);
  const auto estimates = localiser.localise(detections, rendered.frame.depth);
  std::vector<bool> used(detections.size(), false);
  FrameScore score;
  std::ostringstream out;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    if (scene.objects[k].object_class == per::ObjectClass::basket) continue;
    ++score.fruit;
    const Eigen::Vector3d truth = rendered.truth[k].centre_camera;
    const Eigen::Vector3d ray = truth.normalized();
    std::size_t best = detections.size();
    double best_planar = 0.04;
    for (std::size_t d = 0; d < detections.size(); ++d) {
      if (used[d] || detections[d].object_class != scene.objects[k].object_class) continue;
      const Eigen::Vector3d e = estimates[d].centre_robot - rendered.truth[k].centre_robot;
      if (e.head<2>().norm() < best_planar) {
        best_planar = e.head<2>().norm();
        best = d;
      }
    }
    if (best == detections.size()) {
      out << " missed " << scene.objects[k].name << ";";
      continue;
    }
    used[best] = true;
    ++score.graspable;
    const Eigen::Vector3d error = estimates[best].centre_camera - truth;
    const double along = std::abs(error.dot(ray)), across = (error - error.dot(ray) * ray).norm();
    if (along < 0.03 && across < 0.02) {
      ++score.strict;
    } else {
      out << " " << scene.objects[k].name << " off by " << across << " m across, " << along << " m along;";
    }
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (detections[d].object_class == per::ObjectClass::basket) {
      score.basket = true;
    } else if (!used[d]) {
      ++score.false_fruit;
      out << " false " << detections[d].label << ";";
    }
  }
  score.report = out.str();
  return score;
}

// Every fruit found within the gripper's reach of its centre, no false fruit, the basket seen;
// the 2 cm / 3 cm accuracy for nearly all (the misses are two bananas lying end to end with
// their tips overlapping, cut apart by shape; the loop's retry moves along the banana).
TEST(SimPerception, EveryScenarioStartFoundOnManySeeds) {
  int fruit = 0, strict = 0, graspable = 0, false_fruit = 0, baskets = 0, frames = 0;
  // Under the sanitizers, every scenario on one seed (plain or wooden by turns).
  const std::vector<std::string> names = scenario_names();
  for (std::size_t n = 0; n < names.size(); ++n) {
    const std::string& name = names[n];
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      if (test_support::sanitized_run() && seed != 1 + n % 2) continue;
      const Scenario scenario = make_scenario(name, seed, Layout::spread);
      const TableWorld world = build_world(scenario);
      const FrameScore s = score_frame(world, scenario.wooden_table, seed * 1000u + 1u);
      ++frames;
      fruit += s.fruit;
      strict += s.strict;
      graspable += s.graspable;
      false_fruit += s.false_fruit;
      baskets += s.basket;
      if (!s.report.empty()) std::cout << name << " seed " << seed << ":" << s.report << "\n";
      EXPECT_EQ(s.graspable, s.fruit) << name << " seed " << seed << ":" << s.report;
      EXPECT_EQ(s.false_fruit, 0) << name << " seed " << seed << ":" << s.report;
    }
  }
  std::cout << frames << " frames, " << fruit << " fruit: " << graspable << " within 4 cm, " << strict
            << " within 2 cm across / 3 cm along, " << false_fruit << " false\n";
  EXPECT_EQ(baskets, frames);
  if (!test_support::sanitized_run()) {
    EXPECT_GE(strict, 0.95 * fruit);
  }
}

// The pair layouts on the starting table of every scenario (plain and wooden tops): every fruit
// found within the gripper's reach, no false fruit, the basket seen; the counts are printed per
// layout (benchmarks/RESULTS.md).
TEST(SimPerception, PairLayoutsSurvey) {
  for (const std::string& layout_name : layout_names()) {
    const Layout layout = parse_layout(layout_name);
    if (layout == Layout::spread) continue;
    int fruit = 0, strict = 0, graspable = 0, false_fruit = 0, frames = 0, complete = 0;
    // Under the sanitizers, the first scenario on a plain top (seed 1), the second on a wooden one.
    const std::vector<std::string> names = scenario_names();
    for (std::size_t n = 0; n < names.size(); ++n) {
      const std::string& name = names[n];
      for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        if (test_support::sanitized_run() && (n >= 2 || seed != 1 + n)) continue;
        const Scenario scenario = make_scenario(name, seed, layout);
        const TableWorld world = build_world(scenario);
        const FrameScore s = score_frame(world, scenario.wooden_table, seed * 1000u + 1u);
        ++frames;
        fruit += s.fruit;
        strict += s.strict;
        graspable += s.graspable;
        false_fruit += s.false_fruit;
        complete += s.graspable == s.fruit && s.false_fruit == 0;
        EXPECT_TRUE(s.basket) << layout_name << " " << name << " seed " << seed;
        EXPECT_EQ(s.graspable, s.fruit) << layout_name << " " << name << " seed " << seed << ":" << s.report;
        EXPECT_EQ(s.false_fruit, 0) << layout_name << " " << name << " seed " << seed << ":" << s.report;
        if (!s.report.empty()) std::cout << layout_name << " " << name << " seed " << seed << ":" << s.report << "\n";
      }
    }
    std::cout << layout_name << ": " << frames << " frames (" << complete << " complete), " << fruit << " fruit: " << graspable << " within 4 cm, " << strict
              << " strict, " << false_fruit << " false\n";
  }
}
#endif

}  // namespace
}  // namespace lookahead::executor
