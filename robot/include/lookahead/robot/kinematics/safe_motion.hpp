#pragma once
// The thesis' safe-zone motion (Section 5.2, Fig. 5.8) as a timed joint-space trajectory:
// everything at or above `table_height + safe_height` (default 0.30 m above the table) is free
// of obstacles, so a move from the current pose to a target point on the table is the
// "square" path
//   rise    vertically from the current tip position to the safe height (orientation free,
//           each waypoint seeded from the previous one so the wrist stays put);
//   travel  at the safe height around the waist axis (cylindrical interpolation of angle and
//           radius), orientation free, then, still above the target, turn the tool axis
//           from its current direction to straight down;
//   descend vertically to the target with the tool axis pointing down (-z).
// Every waypoint is solved by IK seeded from the previous one, every joint vector is inside the
// limits (continuous joints are unwrapped next to the previous waypoint, so they may leave
// [-pi, pi) rather than spin a full turn), and consecutive waypoints may differ by at most
// max_joint_step per joint (a larger jump means the IK switched branches, which a straight-line
// joint move could turn into a collision; a jump near a singularity first makes the planner halve
// the Cartesian step, up to five times). Times come from the joint velocity limits (scaled by
// velocity_scale).
//
// Nothing is returned to move unless the whole path was solved: the target and the point above
// it are checked first, and any failure returns a status and a message with no waypoints.
//
//   SafeMotionOptions options; options.tool_axis = {1, 0, 0};   // thesis arm: gripper along x
//   IkSolver solver(arm);
//   SafeMotionResult motion = plan_safe_motion(arm, solver, current_joints, target, options);
//   if (motion.status != MotionStatus::ok) report(motion.message);
//
// Exceptions: none: as in ik_solver.hpp, failures are statuses of the result.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "lookahead/robot/kinematics/chain_model.hpp"
#include "lookahead/robot/kinematics/ik_solver.hpp"

namespace lookahead::robot::kinematics {

enum class MotionPhase { start, rise, travel, descend };

enum class MotionStatus {
  ok,
  invalid_input,         // wrong sizes, NaN, start outside the limits, target above safe height
  target_unreachable,    // the target or the point above it cannot be reached pointing down
  waypoint_unreachable,  // an intermediate waypoint had no IK solution
  discontinuity,         // consecutive waypoints more than max_joint_step apart
};

struct SafeMotionOptions {
  double table_height = 0.0;                             // m, z of the table in the base frame
  double safe_height = 0.30;                             // m above the table
  Eigen::Vector3d tool_axis = Eigen::Vector3d::UnitZ();  // approach axis in the tip frame
  double max_cartesian_step = 0.02;                      // m between waypoints
  double max_waist_step = 0.10;                          // rad of travel angle between waypoints
  double max_joint_step = 0.35;   // rad (or m) per joint between consecutive waypoints
  double velocity_scale = 0.5;    // fraction of each joint's velocity limit
  double default_velocity = 0.5;  // rad/s for joints whose URDF gives no velocity limit
  IkOptions ik;                   // tolerances and budget per waypoint (mode is set here)
};

struct TrajectoryPoint {
  double time = 0.0;  // s from the start
  Eigen::VectorXd joints;
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();  // base frame, from FK of joints
  MotionPhase phase = MotionPhase::start;
};

struct SafeMotionResult {
  MotionStatus status = MotionStatus::invalid_input;
  std::string message;  // empty when ok
  std::vector<TrajectoryPoint> points;
  double duration() const { return points.empty() ? 0.0 : points.back().time; }
};

const char* to_string(MotionStatus status);
const char* to_string(MotionPhase phase);

SafeMotionResult plan_safe_motion(const ChainModel& model, IkSolver& solver,
                                  const Eigen::VectorXd& current_joints,
                                  const Eigen::Vector3d& target,
                                  const SafeMotionOptions& options = {});

}  // namespace lookahead::robot::kinematics
