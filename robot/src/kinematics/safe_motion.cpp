// Safe-zone motion planner (see safe_motion.hpp).
#include "lookahead/robot/kinematics/safe_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "lookahead/robot/kinematics/thesis_coordinates.hpp"

namespace lookahead::robot::kinematics {

const char* to_string(MotionStatus status) {
  switch (status) {
    case MotionStatus::ok:
      return "ok";
    case MotionStatus::invalid_input:
      return "invalid input";
    case MotionStatus::target_unreachable:
      return "target unreachable";
    case MotionStatus::waypoint_unreachable:
      return "waypoint unreachable";
    case MotionStatus::discontinuity:
      return "discontinuity";
  }
  return "?";
}

const char* to_string(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::start:
      return "start";
    case MotionPhase::rise:
      return "rise";
    case MotionPhase::travel:
      return "travel";
    case MotionPhase::descend:
      return "descend";
  }
  return "?";
}

namespace {

std::string describe(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(4);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return out.str();
}

SafeMotionResult failure(MotionStatus status, std::string message) {
  SafeMotionResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

// Direction from a to b turned by fraction t (slerp of unit vectors).
Eigen::Vector3d slerp_direction(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  return Eigen::Quaterniond::Identity().slerp(t, Eigen::Quaterniond::FromTwoVectors(a, b)) * a;
}

class Planner {
 public:
  Planner(const ChainModel& model, IkSolver& solver, const SafeMotionOptions& options)
      : model_(model), solver_(solver), options_(options), workspace_(model) {}

  // Solves one waypoint from the previous joints and appends it. A joint jump above
  // max_joint_step (near a singularity) is split: the way from the previous tip position is
  // halved, up to kMaxSplits times, before the waypoint counts as a discontinuity.
  bool add(const Eigen::Vector3d& position, IkGoalMode mode, const Eigen::Vector3d& direction,
           MotionPhase phase, SafeMotionResult& out, int splits = 0) {
    constexpr int kMaxSplits = 5;
    const Eigen::VectorXd previous = out.points.back().joints;
    IkOptions ik = options_.ik;
    ik.mode = mode;
    ik.tool_axis = options_.tool_axis;
    ik.axis_direction = direction;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = position;
    const IkResult result = solver_.solve(previous, target, ik);
    if (result.status != IkStatus::solved) {
      out.status = MotionStatus::waypoint_unreachable;
      out.message = std::string(to_string(phase)) + " waypoint " + describe(position) +
                    " has no IK solution (residual " + std::to_string(result.position_error) +
                    " m, " + std::to_string(result.orientation_error) + " rad)";
      return false;
    }
    // Continuous joints come back in [-pi, pi); unwrap them next to the previous waypoint so
    // the trajectory never spins a full turn at +-pi.
    Eigen::VectorXd joints = result.joints;
    for (int i = 0; i < model_.joint_count(); ++i) {
      if (model_.joints()[static_cast<std::size_t>(i)].type == JointType::continuous) {
        joints[i] = previous[i] + std::remainder(joints[i] - previous[i], 2.0 * std::numbers::pi);
      }
    }
    const double step = (joints - previous).cwiseAbs().maxCoeff();
    if (step > options_.max_joint_step) {
      if (splits < kMaxSplits) {
        const Eigen::Vector3d middle = 0.5 * (out.points.back().tip_position + position);
        const Eigen::Vector3d middle_direction =
            mode == IkGoalMode::position_and_axis
                ? slerp_direction(current_axis(previous), direction, 0.5)
                : direction;
        return add(middle, mode, middle_direction, phase, out, splits + 1) &&
               add(position, mode, direction, phase, out, splits + 1);
      }
      out.status = MotionStatus::discontinuity;
      out.message = std::string(to_string(phase)) + " waypoint " + describe(position) +
                    " needs a joint jump of " + std::to_string(step) + " (limit " +
                    std::to_string(options_.max_joint_step) + ")";
      return false;
    }
    TrajectoryPoint point;
    point.joints = joints;
    point.tip_position = forward_kinematics(model_, joints, workspace_).translation();
    point.phase = phase;
    point.time = out.points.back().time + segment_time(previous, joints);
    out.points.push_back(std::move(point));
    return true;
  }

  Eigen::Vector3d current_axis(const Eigen::VectorXd& joints) {
    return forward_kinematics(model_, joints, workspace_).linear() *
           options_.tool_axis.normalized();
  }

  double segment_time(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
    double time = 0.0;
    for (int i = 0; i < model_.joint_count(); ++i) {
      const ChainJoint& joint = model_.joints()[static_cast<std::size_t>(i)];
      const double limit =
          joint.max_velocity > 0.0 ? joint.max_velocity : options_.default_velocity;
      time = std::max(time, std::abs(to[i] - from[i]) / (limit * options_.velocity_scale));
    }
    return time;
  }

  // Checks that `position` can be reached pointing down, from `seed`.
  bool reachable_pointing_down(const Eigen::VectorXd& seed, const Eigen::Vector3d& position) {
    IkOptions ik = options_.ik;
    ik.mode = IkGoalMode::position_and_axis;
    ik.tool_axis = options_.tool_axis;
    ik.axis_direction = -Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = position;
    return solver_.solve(seed, target, ik).status == IkStatus::solved;
  }

 private:
  const ChainModel& model_;
  IkSolver& solver_;
  const SafeMotionOptions& options_;
  KinematicsWorkspace workspace_;
};

std::string validate(const ChainModel& model, const Eigen::VectorXd& current,
                     const Eigen::Vector3d& target, const SafeMotionOptions& options) {
  if (current.size() != model.joint_count()) {
    return "current joints have " + std::to_string(current.size()) + " values, the chain has " +
           std::to_string(model.joint_count());
  }
  if (!current.allFinite()) return "current joints contain NaN or infinite values";
  if (!model.within_limits(current, 1e-6)) return "current joints are outside the limits";
  if (!target.allFinite()) return "target is not finite";
  if (!std::isfinite(options.table_height) || !(options.safe_height > 0.0)) {
    return "safe height must be positive and the table height finite";
  }
  if (!(options.max_cartesian_step > 0.0) || !(options.max_waist_step > 0.0) ||
      !(options.max_joint_step > 0.0) || !(options.velocity_scale > 0.0) ||
      !(options.default_velocity > 0.0)) {
    return "steps, velocity scale and default velocity must be positive";
  }
  if (!options.tool_axis.allFinite() || options.tool_axis.norm() < 1e-9) {
    return "tool axis must be a finite non-zero vector";
  }
  if (target.z() < options.table_height)
    return "target " + describe(target) + " is below the table";
  if (target.z() > options.table_height + options.safe_height) {
    return "target " + describe(target) + " is above the safe height";
  }
  return {};
}

int steps_for(double length, double max_step) {
  return std::max(1, static_cast<int>(std::ceil(length / max_step - 1e-9)));
}

const Eigen::Vector3d kDown = -Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kNoAxis = Eigen::Vector3d::UnitZ();  // unused in position-only mode

// Each phase appends its waypoints to `out` and returns false when one has no IK solution.

// Rise (or sink) vertically to the safe height, orientation free.
bool rise(Planner& planner, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
          const SafeMotionOptions& options, SafeMotionResult& out) {
  if (std::abs(from.z() - to.z()) <= 1e-9) return true;
  const int steps = steps_for(std::abs(to.z() - from.z()), options.max_cartesian_step);
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!planner.add(from + t * (to - from), IkGoalMode::position_only, kNoAxis, MotionPhase::rise,
                     out)) {
      return false;
    }
  }
  return true;
}

// Travel at the safe height around the waist axis (cylindrical interpolation), orientation
// free, seeded from the previous waypoint.
bool travel(Planner& planner, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
            const SafeMotionOptions& options, SafeMotionResult& out) {
  const CylindricalPoint from = cylindrical_from_cartesian(start);
  const CylindricalPoint to = cylindrical_from_cartesian(end);
  double delta_angle = to.angle - from.angle;
  if (delta_angle > std::numbers::pi) delta_angle -= 2.0 * std::numbers::pi;
  if (delta_angle < -std::numbers::pi) delta_angle += 2.0 * std::numbers::pi;
  if (from.radius < 1e-9 || to.radius < 1e-9) delta_angle = 0.0;
  const double arc =
      std::hypot(to.radius - from.radius, 0.5 * (from.radius + to.radius) * delta_angle);
  if (arc <= 1e-9) return true;
  const int steps = std::max(steps_for(arc, options.max_cartesian_step),
                             steps_for(std::abs(delta_angle), options.max_waist_step));
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    CylindricalPoint point;
    point.angle = from.angle + t * delta_angle;
    point.radius = from.radius + t * (to.radius - from.radius);
    point.height = start.z();
    const Eigen::Vector3d position = k == steps ? end : cartesian_from_cylindrical(point);
    if (!planner.add(position, IkGoalMode::position_only, kNoAxis, MotionPhase::travel, out)) {
      return false;
    }
  }
  return true;
}

// Still in the safe zone above the target: turn the tool axis down.
bool turn_down(Planner& planner, const Eigen::Vector3d& above_target,
               const SafeMotionOptions& options, SafeMotionResult& out) {
  const Eigen::Vector3d axis_start = planner.current_axis(out.points.back().joints);
  const double axis_turn = std::acos(std::clamp(axis_start.dot(kDown), -1.0, 1.0));
  if (axis_turn <= options.ik.orientation_tolerance) return true;
  const int steps = steps_for(axis_turn, options.max_waist_step);
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!planner.add(above_target, IkGoalMode::position_and_axis,
                     slerp_direction(axis_start, kDown, t), MotionPhase::travel, out)) {
      return false;
    }
  }
  return true;
}

// Descend vertically, pointing down.
bool descend(Planner& planner, const Eigen::Vector3d& above_target, const Eigen::Vector3d& target,
             const SafeMotionOptions& options, SafeMotionResult& out) {
  const int steps = steps_for(above_target.z() - target.z(), options.max_cartesian_step);
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!planner.add(above_target + t * (target - above_target), IkGoalMode::position_and_axis,
                     kDown, MotionPhase::descend, out)) {
      return false;
    }
  }
  return true;
}

}  // namespace

SafeMotionResult plan_safe_motion(const ChainModel& model, IkSolver& solver,
                                  const Eigen::VectorXd& current_joints,
                                  const Eigen::Vector3d& target, const SafeMotionOptions& options) {
  if (std::string problem = validate(model, current_joints, target, options); !problem.empty()) {
    return failure(MotionStatus::invalid_input, problem);
  }
  Planner planner(model, solver, options);
  const double safe_z = options.table_height + options.safe_height;
  const Eigen::Vector3d above_target(target.x(), target.y(), safe_z);
  // Check the end of the motion before planning any of it.
  if (!planner.reachable_pointing_down(current_joints, target)) {
    return failure(MotionStatus::target_unreachable,
                   "target " + describe(target) + " cannot be reached with the tool pointing down");
  }
  if (!planner.reachable_pointing_down(current_joints, above_target)) {
    return failure(MotionStatus::target_unreachable, "the safe point " + describe(above_target) +
                                                         " above the target cannot be "
                                                         "reached with the tool pointing down");
  }

  SafeMotionResult out;
  out.status = MotionStatus::ok;
  KinematicsWorkspace workspace(model);
  TrajectoryPoint start;
  start.joints = model.wrap_into_limits(current_joints);
  start.tip_position = forward_kinematics(model, current_joints, workspace).translation();
  start.phase = MotionPhase::start;
  out.points.push_back(start);
  const Eigen::Vector3d above_start(start.tip_position.x(), start.tip_position.y(), safe_z);
  const bool planned = rise(planner, start.tip_position, above_start, options, out) &&
                       travel(planner, above_start, above_target, options, out) &&
                       turn_down(planner, above_target, options, out) &&
                       descend(planner, above_target, target, options, out);
  if (!planned) out.points.clear();
  return out;
}

}  // namespace lookahead::robot::kinematics
