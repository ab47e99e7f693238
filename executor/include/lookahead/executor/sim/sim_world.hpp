#pragma once
// The simulated table world on the real robot libraries: the executor's skills and
// observations go through the same code as on hardware, only the world is simulated.
//
// Observe: the TableWorld's fruit and basket become a perception::Scene, the synthetic
//   renderer draws a Kinect v1 RGB-D frame (noise, projector shadow, occlusion) from a camera
//   looking at the table from its far side, the colour detector finds the fruit and the basket,
//   the localiser turns masks and depth into 3-D centres in the robot frame.
//   Not rendered: the basket's contents (Section 5.2.1: the camera cannot see into it) and, in
//   the `occluded` scenario, the hidden fruit while the front fruit stays in place (the
//   occlusion is scripted: at this camera's elevation a fruit cannot fully hide another).
// Act: pick-and-place as two safe-zone motions (kinematics::plan_safe_motion on the thesis
//   arm URDF, tool x axis pointing down), both planned before anything moves; the joint
//   trajectory is streamed to the arm driver (dynamixel::Arm) talking Protocol 1.0 to the
//   Dynamixel simulator over a pseudo-terminal; the gripper closes and the grasp is the
//   driver's load check (the simulator's fingers stall on a fruit when one is between them,
//   not when a slip is scripted); the held fruit follows the gripper and lands where the
//   gripper opens (in the basket when above it, else on the table).
//
// Exceptions: WorldError, as each function says.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"
#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/table_world.hpp"

namespace lookahead::executor {

struct SimWorldOptions {
  std::string data_dir;                 // repository root (URDF, arm and camera configs)
  std::uint32_t seed = 1;               // sensor noise, IK restarts
  double safe_height = 0.20;            // m above the table for the travel phase
  double speedup = 2.0;                 // trajectory time scale (servos run at full speed)
  Point3 camera_eye{0.80, 0.05, 0.60};  // robot frame, m
  Point3 camera_target{0.22, 0.05, 0.0};
  bool wooden_table = false;            // a wooden top (grain) instead of plain laminate
  // How every IK search (the ready pose, each waypoint of a safe-zone motion) is bounded:
  // > 0, at most this many solver restarts, so that a motion is found or not the same way on
  // any machine, loaded or under the sanitizers; 0, the solver's wall-clock budget instead.
  int ik_restarts = 64;
};

// The last frame seen, with the renderer's ground truth, for tests and tools.
struct SimFrameTruth {
  struct Object {
    std::string object_class;
    Point3 centre;
    double visible_fraction = 0.0;
  };
  std::vector<Object> objects;
};

class SimWorld : public ObservationSource, public SkillExecutor {
 public:
  // Starts the Dynamixel simulator on a pty, opens it with the arm driver, initialises the
  // arm and moves it to its ready pose. Throws WorldError with the cause on any failure.
  SimWorld(TableWorld& world, SimWorldOptions options);
  ~SimWorld() override;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  Observation observe() override;
  SkillOutcome execute(const SkillCall& call) override;

  const std::vector<std::string>& events() const { return events_; }
  const std::vector<std::string>& notes() const { return notes_; }
  const SimFrameTruth& last_truth() const { return truth_; }
  int actions() const { return actions_; }
  // The pty the simulated servos answer on.
  std::string port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TableWorld& world_;
  std::vector<std::string> events_;
  std::vector<std::string> notes_;
  SimFrameTruth truth_;
  int actions_ = 0;
};

}  // namespace lookahead::executor
