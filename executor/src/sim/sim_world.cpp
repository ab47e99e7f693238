#include "lookahead/executor/sim/sim_world.hpp"
#include "lookahead/executor/sim/sim_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include <Eigen/Geometry>

#include "lookahead/robot/dynamixel/arm.hpp"
#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/pty_simulator.hpp"
#include "lookahead/robot/kinematics/chain_model.hpp"
#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "lookahead/robot/kinematics/ik_solver.hpp"
#include "lookahead/robot/kinematics/safe_motion.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/scene.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::executor {

namespace dxl = robot::dynamixel;
namespace kin = robot::kinematics;
namespace per = robot::perception;

namespace {

using Clock = std::chrono::steady_clock;

using lookahead::support::seconds_since;

Eigen::Vector3d to_eigen(const Point3& p) {
  return {p.x, p.y, p.z};
}
Point3 to_point(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// Where the finger stalls on a fruit of this class (joint angle, rad).
double finger_block_angle(const std::string& object_class) {
  return (object_class == "banana" ? 5.0 : 15.0) * 3.14159265358979323846 / 180.0;
}

// Bounds an IK search by restarts only (see SimWorldOptions::ik_restarts): the wall-clock
// budget is then a guard against a hang that no search comes near.
void bound_ik(kin::IkOptions& ik, int restarts) {
  if (restarts <= 0) return;
  ik.max_attempts = restarts;
  ik.time_budget = std::chrono::minutes(10);
}

}  // namespace

struct SimWorld::Impl {
  SimWorldOptions options;
  // Perception.
  per::RgbdCalibration calibration = per::kinect_v1_registered();
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  std::unique_ptr<per::TabletopDetector> detector;
  std::unique_ptr<per::Localiser> localiser;
  unsigned frame = 0;
  // Kinematics.
  std::unique_ptr<kin::ChainModel> model;
  std::unique_ptr<kin::IkSolver> solver;
  kin::SafeMotionOptions motion;
  // Arm on the Dynamixel simulator.
  dxl::ArmConfig arm_config;
  std::unique_ptr<dxl::PtySimulator> simulator;
  std::unique_ptr<dxl::Arm> arm;
  std::vector<std::string> chain_joints;   // URDF names, chain order
  std::vector<std::size_t> finger_joints;  // arm config indices

  Eigen::VectorXd read_chain_joints() {
    const dxl::JointState state = arm->read_state();
    Eigen::VectorXd q(static_cast<Eigen::Index>(chain_joints.size()));
    for (std::size_t i = 0; i < chain_joints.size(); ++i) {
      q[static_cast<Eigen::Index>(i)] = state.position.at(*arm_config.joint_index(chain_joints[i]));
    }
    return q;
  }

  std::map<std::string, double> goals_of(const Eigen::VectorXd& q) const {
    std::map<std::string, double> goals;
    for (std::size_t i = 0; i < chain_joints.size(); ++i) {
      goals[chain_joints[i]] = q[static_cast<Eigen::Index>(i)];
    }
    return goals;
  }

  // Streams a trajectory at its own timing (scaled), then waits for the last point.
  double follow(const kin::SafeMotionResult& trajectory) {
    const auto start = Clock::now();
    for (const auto& point : trajectory.points) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(point.time / options.speedup));
      std::this_thread::sleep_until(due);
      arm->command(goals_of(point.joints));
    }
    const dxl::MoveResult result =
        arm->move_and_wait(goals_of(trajectory.points.back().joints), 5.0, 0.03);
    if (result.status != dxl::MoveStatus::Reached) {
      throw dxl::DynamixelError(dxl::ErrorKind::Timeout,
                                "arm did not reach the end of the motion (error " +
                                    std::to_string(result.max_error) + " rad)");
    }
    return seconds_since(start);
  }

  bool within_driver_limits(const Eigen::VectorXd& q) const {
    for (std::size_t i = 0; i < chain_joints.size(); ++i) {
      const dxl::JointConfig& joint = arm_config.joints[*arm_config.joint_index(chain_joints[i])];
      const double value = q[static_cast<Eigen::Index>(i)];
      if (value < joint.min_position || value > joint.max_position) return false;
    }
    return true;
  }

  bool within_driver_limits(const kin::SafeMotionResult& trajectory) const {
    for (const auto& point : trajectory.points) {
      if (!within_driver_limits(point.joints)) return false;
    }
    return true;
  }

  Point3 tip_position(const Eigen::VectorXd& q) const {
    return to_point(kin::forward_kinematics(*model, q).translation());
  }

  void set_finger_objects(const std::string& object_class, bool present) {
    simulator->with_chain([&](dxl::SimulatedChain& chain) {
      for (std::size_t index : finger_joints) {
        const dxl::JointConfig& joint = arm_config.joints[index];
        if (!present) {
          chain.set_object(joint.id, std::nullopt);
          continue;
        }
        const double servo = dxl::joint_to_servo_radians(joint, finger_block_angle(object_class));
        chain.set_object(joint.id, dxl::radians_to_ticks(joint.model, servo), -joint.direction);
      }
    });
  }
};

SimWorld::SimWorld(TableWorld& world, SimWorldOptions options)
    : impl_(std::make_unique<Impl>()), world_(world) {
  Impl& s = *impl_;
  s.options = options;
  const std::filesystem::path root(options.data_dir);
  try {
    s.camera_pose = per::look_at(to_eigen(options.camera_eye), to_eigen(options.camera_target));
    s.calibration.camera_to_robot = s.camera_pose;
    s.localiser = std::make_unique<per::Localiser>(s.calibration);
    s.detector = std::make_unique<per::TabletopDetector>(s.calibration);

    s.model = std::make_unique<kin::ChainModel>(kin::load_chain_from_file(
        (root / "robot/urdf/thesis_arm.urdf").string(), "base_link", "gripper_tip"));
    s.solver = std::make_unique<kin::IkSolver>(*s.model);
    s.motion.safe_height = options.safe_height;
    s.motion.tool_axis = Eigen::Vector3d::UnitX();
    s.motion.velocity_scale = 1.0;
    s.motion.ik.random_seed = options.seed;
    bound_ik(s.motion.ik, options.ik_restarts);
    for (const auto& joint : s.model->joints()) s.chain_joints.push_back(joint.name);

    s.arm_config = dxl::load_arm_config((root / "robot/config/thesis_arm.json").string());
    // The simulated servos run at full speed so that a scenario takes seconds, not minutes,
    // and take the URDF's joint limits where the URDF has them (the kinematics model's
    // limits are the ones the motions are planned in).
    for (auto& joint : s.arm_config.joints) {
      joint.moving_speed = 0.0;
      for (const auto& urdf_joint : s.model->joints()) {
        if (urdf_joint.name == joint.urdf_joint && urdf_joint.bounded()) {
          // ... but never beyond +-179 degrees, where the servo's tick range ends.
          const double servo_edge = 179.0 * 3.14159265358979323846 / 180.0;
          joint.min_position = std::max(urdf_joint.lower, -servo_edge);
          joint.max_position = std::min(urdf_joint.upper, servo_edge);
        }
      }
    }
    s.simulator = std::make_unique<dxl::PtySimulator>(dxl::SimulatorConfig::from_arm(s.arm_config));
    s.arm_config.port = s.simulator->slave_path();
    // The servos are a thread of this process behind a pty, not a USB adapter: a reply is late
    // only when the machine is loaded and the thread is not scheduled (seen with many
    // scenarios in parallel, and under the sanitizers). Wait up to a second before calling it a
    // timeout; a reply on time costs nothing more, so nothing else changes.
    s.arm_config.bus.latency = std::max(s.arm_config.bus.latency, std::chrono::microseconds(1000000));
    if (s.arm_config.gripper) {
      for (const auto& name : s.arm_config.gripper->joints) {
        s.finger_joints.push_back(*s.arm_config.joint_index(name));
      }
    }
    s.arm = std::make_unique<dxl::Arm>(s.arm_config);
    // On a loaded machine the first pings over the fresh pty can time out: retry a little.
    for (int attempt = 1;; ++attempt) {
      try {
        s.arm->initialise();
        break;
      } catch (const dxl::DynamixelError&) {
        if (attempt == 3) throw;
      }
    }
    s.arm->open_gripper(3.0);
    // Ready pose: above the workspace at the safe height, gripper pointing down (the servos
    // start stretched straight up, from where the safe-zone motion's rise is a branch jump).
    kin::IkOptions ik = s.motion.ik;
    ik.mode = kin::IkGoalMode::position_and_axis;
    ik.tool_axis = Eigen::Vector3d::UnitX();
    ik.axis_direction = -Eigen::Vector3d::UnitZ();
    ik.time_budget = std::chrono::milliseconds(50);
    bound_ik(ik, options.ik_restarts);
    Eigen::Isometry3d ready = Eigen::Isometry3d::Identity();
    ready.translation() = Eigen::Vector3d(0.22, 0.0, options.safe_height);
    // The first solution inside the driver's joint limits (the waist is continuous in the
    // URDF but limited to +-175 degrees by its servo).
    std::optional<Eigen::VectorXd> ready_joints;
    Eigen::VectorXd seed = s.model->middle_configuration();
    for (std::uint32_t attempt = 0; attempt < 20 && !ready_joints; ++attempt) {
      ik.random_seed = options.seed + attempt;
      const kin::IkResult pose = s.solver->solve(seed, ready, ik);
      if (pose.status == kin::IkStatus::solved && s.within_driver_limits(pose.joints)) {
        ready_joints = pose.joints;
      }
    }
    if (!ready_joints)
      throw WorldError("no IK solution inside the joint limits for the ready pose");
    const dxl::MoveResult moved = s.arm->move_and_wait(s.goals_of(*ready_joints), 10.0, 0.03);
    if (moved.status != dxl::MoveStatus::Reached)
      throw WorldError("the arm did not reach its ready pose");
  } catch (const WorldError&) {
    throw;
  } catch (const std::exception& error) {
    throw WorldError(std::string("simulation could not start: ") + error.what());
  }
  notes_.push_back("world: simulation; camera: Kinect v1 model at " +
                   format_point(options.camera_eye) + " looking at " +
                   format_point(options.camera_target) +
                   "; detector: tabletop (support plane, objects above it, shape and colour models)");
  notes_.push_back("arm: thesis_arm.urdf + robot/config/thesis_arm.json, Dynamixel simulator on " +
                   s.arm_config.port + "; safe height " + std::to_string(options.safe_height) +
                   " m");
  notes_.push_back(
      "not rendered: the basket's contents (unseen by assumption), and a scripted "
      "hidden fruit while its front fruit stays in place");
}

SimWorld::~SimWorld() {
  if (impl_ && impl_->arm) impl_->arm->emergency_stop();
  if (impl_ && impl_->simulator) impl_->simulator->stop();
}

std::string SimWorld::port() const {
  return impl_->arm_config.port;
}

Observation SimWorld::observe() {
  Impl& s = *impl_;
  for (auto& event : world_.apply_disturbances(actions_)) events_.push_back(std::move(event));
  const per::Scene scene = sim_scene(world_, SimCamera{s.options.camera_eye, s.options.camera_target},
                                     s.options.seed * 1000u + ++s.frame, s.options.wooden_table);
  per::RenderedFrame rendered;
  try {
    rendered = per::render(scene, s.calibration);
  } catch (const std::exception& error) {
    throw WorldError(std::string("rendering failed: ") + error.what());
  }
  truth_.objects.clear();
  for (const auto& t : rendered.truth) {
    truth_.objects.push_back(SimFrameTruth::Object{per::to_string(t.object_class),
                                                   to_point(t.centre_robot), t.visible_fraction()});
  }

  Observation observation;
  observation.source = "simulated frame " + std::to_string(s.frame);
  const auto detection_start = Clock::now();
  const std::vector<per::Detection> detections = s.detector->detect(rendered.frame);
  observation.detection_seconds = seconds_since(detection_start);
  const auto localisation_start = Clock::now();
  const std::vector<per::ObjectEstimate> estimates =
      s.localiser->localise(detections, rendered.frame.depth);
  observation.localisation_seconds = seconds_since(localisation_start);
  for (const auto& estimate : estimates) {
    if (!estimate.valid) continue;
    const per::Detection& d = detections[estimate.detection_index];
    const Eigen::Vector3d axis = s.camera_pose.linear() * d.axis_camera;
    observation.objects.push_back(ObservedObject{per::to_string(d.object_class), d.confidence,
                                                 to_point(estimate.centre_robot),
                                                 estimate.depth_pixels, to_point(axis)});
  }
  return observation;
}

SkillOutcome SimWorld::execute(const SkillCall& call) {
  Impl& s = *impl_;
  ++actions_;
  SkillOutcome outcome;
  // Grasp the centre of a fruit resting on the table (the estimate's height is noisier than
  // the known resting height); out of a container, the point the binding computed.
  Point3 pick = call.from;
  if (call.from_container.empty()) pick.z = FruitGeometry::height(call.object_class) / 2.0;
  Point3 place = call.to;
  const auto start = Clock::now();
  try {
    if (s.arm->stopped()) s.arm->initialise();
    const Eigen::VectorXd q0 = s.read_chain_joints();
    // Both motions are planned before anything moves; a plan whose joints leave the servos'
    // configured limits (narrower than the URDF's for some joints) is retried with other IK
    // restarts, then reported unreachable.
    kin::SafeMotionResult to_pick, to_place;
    std::string why;
    for (std::uint32_t attempt = 0; attempt < 4; ++attempt) {
      s.motion.ik.random_seed =
          s.options.seed + 97u * attempt + static_cast<std::uint32_t>(actions_);
      to_pick = kin::plan_safe_motion(*s.model, *s.solver, q0, to_eigen(pick), s.motion);
      if (to_pick.status != kin::MotionStatus::ok) {
        why = "no safe-zone motion to " + format_point(pick) + ": " + to_pick.message;
        break;
      }
      to_place = kin::plan_safe_motion(*s.model, *s.solver, to_pick.points.back().joints,
                                       to_eigen(place), s.motion);
      if (to_place.status != kin::MotionStatus::ok) {
        why = "no safe-zone motion to " + format_point(place) + ": " + to_place.message;
        break;
      }
      if (s.within_driver_limits(to_pick) && s.within_driver_limits(to_place)) {
        why.clear();
        break;
      }
      why = "every safe-zone motion found leaves the servos' joint limits";
    }
    if (!why.empty()) {
      outcome.status = SkillStatus::unreachable;
      outcome.message = why;
      return outcome;
    }
    s.arm->open_gripper(3.0);
    s.follow(to_pick);
    // What is between the fingers now, where the arm really is.
    const Point3 tip = s.tip_position(s.read_chain_joints());
    std::optional<WorldFruit> fruit = world_.take(tip, !call.from_container.empty(), 0.04);
    const bool slips = fruit && world_.next_grasp_slips();
    if (fruit && !slips) s.set_finger_objects(fruit->object_class, true);
    const dxl::GraspResult grasp = s.arm->close_gripper(3.0);
    if (grasp.status != dxl::GraspStatus::Grasped) {
      if (fruit) {
        // Not held: it stays (nudged by the fingers) where it was.
        Point3 at = fruit->position;
        at.x += 0.01;
        if (call.from_container.empty()) {
          world_.put_on_table(*fruit, at);
        } else {
          world_.put_in_basket(*fruit);
        }
      }
      s.set_finger_objects("", false);
      s.arm->open_gripper(3.0);
      outcome.status = SkillStatus::grasp_failed;
      outcome.message = std::string("gripper ") + std::string(dxl::to_string(grasp.status)) +
                        " at " + format_point(tip) +
                        (fruit ? " (the fruit slipped)" : " (nothing there)");
      outcome.motion_seconds = seconds_since(start);
      return outcome;
    }
    s.follow(to_place);
    s.arm->open_gripper(3.0);
    s.set_finger_objects("", false);
    const Point3 released = s.tip_position(s.read_chain_joints());
    if (planar_distance(released, world_.basket_centre()) < FruitGeometry::basket_radius) {
      world_.put_in_basket(*fruit);
    } else {
      world_.put_on_table(*fruit, released);
    }
  } catch (const dxl::DynamixelError& error) {
    outcome.status = SkillStatus::hardware_error;
    outcome.message = error.what();
  } catch (const std::exception& error) {
    outcome.status = SkillStatus::hardware_error;
    outcome.message = error.what();
  }
  outcome.motion_seconds = seconds_since(start);
  return outcome;
}

}  // namespace lookahead::executor
