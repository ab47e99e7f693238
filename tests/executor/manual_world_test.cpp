// Manual mode: actions printed for a person, observations from rendered frames on disk (what a
// person's camera would have recorded after each action), through the same loop.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "lookahead/executor/core/run_lookahead.hpp"
#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/manual_world.hpp"
#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#endif

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
namespace per = robot::perception;

TEST(ManualWorld, PersonStacksTwoApplesFromFrames) {
  const auto dir = std::filesystem::temp_directory_path() / "executor_manual_frames";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Frame k: the table after k apples went into the basket (its contents are not drawn).
  const std::vector<std::vector<std::pair<double, double>>> tables = {
      {{0.15, 0.20}, {0.28, 0.08}}, {{0.15, 0.20}}, {}};
  per::RgbdCalibration calibration;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    per::Scene scene;
    scene.camera_to_robot = per::look_at({0.80, 0.05, 0.60}, {0.22, 0.05, 0.0});
    scene.seed = 5 + static_cast<unsigned>(k);
    scene.add_basket(0.175, -0.18);
    for (const auto& [x, y] : tables[k]) scene.add_apple(x, y);
    const per::RenderedFrame rendered = per::render(scene);
    calibration = rendered.calibration;
    char name[32];
    std::snprintf(name, sizeof name, "%04zu", k);
    per::save_frame(rendered.frame, (dir / (std::string(name) + "_rgb.png")).string(),
                    (dir / (std::string(name) + "_depth.png")).string());
  }
  per::save_calibration(calibration, (dir / "camera.json").string());

  TableStackBinding binding(load_table_stack_config(
      std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/fruit-stacking.json",
      LOOKAHEAD_SOURCE_DIR));
  LibraryPlanner planner(binding.domain_path());
  std::istringstream person("\n\n");
  std::ostringstream printed;
  ManualWorld world(ManualWorldOptions{dir.string(), (dir / "camera.json").string(), true}, person,
                    printed);
  const RunResult r = run_lookahead(binding, planner, world, world);
  EXPECT_EQ(r.status, RunStatus::goal_reached) << r.reason;
  EXPECT_EQ(r.actions, 2);
  EXPECT_EQ(r.replans, 0);
  EXPECT_NE(printed.str().find("ACTION: move the apple"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("to the top of basket1"), std::string::npos);
  // Frames used up: a further observation is an error, not a crash.
  EXPECT_THROW(world.observe(), WorldError);
  std::filesystem::remove_all(dir);
}

TEST(ManualWorld, EmptyFolderIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "executor_manual_empty";
  std::filesystem::create_directories(dir);
  std::istringstream in;
  std::ostringstream out;
  const std::string camera = LOOKAHEAD_SOURCE_DIR "/robot/config/camera_kinect_v1.json";
  try {
    ManualWorld(ManualWorldOptions{dir.string(), camera, false}, in, out);
    ADD_FAILURE() << "an empty folder was accepted";
  } catch (const WorldError& error) {
    EXPECT_EQ(std::string(error.what()).find("camera-to-robot"), std::string::npos) << error.what();
  }
  std::filesystem::remove_all(dir);
}

// A calibration without the camera's pose in the robot frame would make the person move fruit
// to camera coordinates: refused before any instruction is given.
TEST(ManualWorld, CameraWithoutRobotTransformIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "executor_manual_identity";
  std::filesystem::create_directories(dir);
  per::save_calibration(per::kinect_v1_registered(), (dir / "camera.json").string());
  std::istringstream in;
  std::ostringstream out;
  try {
    ManualWorld(ManualWorldOptions{dir.string(), (dir / "camera.json").string(), false}, in, out);
    ADD_FAILURE() << "an identity camera-to-robot transform was accepted";
  } catch (const WorldError& error) {
    EXPECT_NE(std::string(error.what()).find("camera-to-robot"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(out.str().empty());
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace lookahead::executor
