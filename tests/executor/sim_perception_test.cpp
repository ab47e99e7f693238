// Perception on the simulation's own frames: for every scenario's starting table on many
// seeds (plain and wooden tops), the tabletop detector finds every visible fruit once, within
// 2 cm across the viewing ray and 3 cm along it, and reports no other fruit.

#include <gtest/gtest.h>

#include <sstream>

#include "lookahead/executor/scenario.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim_scene.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"
#endif

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
namespace per = robot::perception;

// Misses and false fruit of one frame, as text (empty when perfect).
std::string frame_errors(const TableWorld& world, bool wooden, unsigned frame_seed) {
  const per::Scene scene = sim_scene(world, SimCamera{}, frame_seed, wooden);
  const per::RenderedFrame rendered = per::render(scene);
  const per::TabletopDetector detector(rendered.calibration);
  const std::vector<per::Detection> detections = detector.detect(rendered.frame);
  const per::Localiser localiser(rendered.calibration);
  const auto estimates = localiser.localise(detections, rendered.frame.depth);
  std::vector<bool> used(detections.size(), false);
  std::ostringstream out;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    if (scene.objects[k].object_class == per::ObjectClass::basket) continue;
    const Eigen::Vector3d truth = rendered.truth[k].centre_camera;
    const Eigen::Vector3d ray = truth.normalized();
    bool found = false;
    for (std::size_t d = 0; d < detections.size() && !found; ++d) {
      if (used[d] || detections[d].object_class != scene.objects[k].object_class) continue;
      const Eigen::Vector3d error = estimates[d].centre_camera - truth;
      const double along = std::abs(error.dot(ray)), across = (error - error.dot(ray) * ray).norm();
      found = used[d] = along < 0.03 && across < 0.02;
    }
    if (!found) {
      out << " missed " << scene.objects[k].name << " at (" << scene.objects[k].centre.x() << ", "
          << scene.objects[k].centre.y() << ");";
    }
  }
  bool basket = false;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (detections[d].object_class == per::ObjectClass::basket) {
      basket = true;
    } else if (!used[d]) {
      out << " false " << detections[d].label << " at (" << estimates[d].centre_robot.x() << ", "
          << estimates[d].centre_robot.y() << ");";
    }
  }
  if (!basket) out << " no basket;";
  return out.str();
}

TEST(SimPerception, EveryScenarioStartFoundOnManySeeds) {
  int frames = 0, bad = 0;
  for (const auto& name : scenario_names()) {
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      const Scenario scenario = make_scenario(name, seed);
      const TableWorld world = build_world(scenario);
      const std::string errors = frame_errors(world, scenario.wooden_table, seed * 1000u + 1u);
      ++frames;
      if (!errors.empty()) {
        ++bad;
        ADD_FAILURE() << name << " seed " << seed << ":" << errors;
      }
    }
  }
  EXPECT_EQ(bad, 0) << "of " << frames << " frames";
}
#endif

}  // namespace
}  // namespace lookahead::executor
