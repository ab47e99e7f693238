#pragma once
// Inverse kinematics: joint values that put the chain's tip at a target pose.
//
//   IkSolver solver(arm);                           // arm: ChainModel, must outlive the solver
//   IkOptions options;                              // tolerances 1e-5, 5 ms budget, full pose
//   IkResult r = solver.solve(seed, target, options);
//   if (r.status == IkStatus::solved) use(r.joints);
//
// Goal modes (IkOptions::mode):
//   full_pose          position and orientation of the tip frame;
//   position_only      the tip origin only (orientation free);
//   position_and_axis  the tip origin plus the direction of one tool axis: the unit vector
//                      options.tool_axis (tip frame) must point along options.axis_direction
//                      (base frame), e.g. tool x pointing down = {1,0,0} -> {0,0,-1}. A 5-DOF
//                      arm cannot reach every 6-D pose, but it can point its gripper down.
//
// Errors are measured in the base frame: position_error = |p - p_target| (m);
// orientation_error = angle of R_target * R^T (full pose) or the angle between the tool axis
// and the wanted direction (axis mode), in rad; 0 for position only. Solved means both are
// within the tolerances.
//
// Algorithm (TRAC-IK's recipe, made deterministic): attempts start from the seed wrapped into
// the limits, then from uniformly random configurations inside the limits (continuous joints:
// [-pi, pi)) drawn from std::mt19937(options.random_seed), until one converges or the time
// budget runs out. Each attempt is a damped least-squares (Levenberg-Marquardt) Newton loop
// with an analytic Jacobian, error-adaptive damping and a backtracking line search, or an NLopt
// SLSQP run on the squared pose error with analytic gradients and the joint bounds
// (IkOptions::solver picks dls, nlopt, or both interleaved). Continuous joints are unbounded;
// revolute joints leaving their range are wrapped by 2*pi when that lands inside, else clamped.
// The answer for given inputs and random_seed is reproducible as long as the budget is not hit
// (set max_attempts for runs that must not depend on the clock). Unreachable targets return
// the best configuration found, status best_effort, with its residuals.
//
// Cost: no heap allocation inside the solve loop (fixed-capacity Eigen types, one workspace per
// solver); one IkSolver per thread.
//
// Exceptions: none: invalid input (a seed of the wrong size, values that are not finite) and
//  unreachable targets are statuses of the result, with a message.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "lookahead/robot/kinematics/chain_model.hpp"

namespace lookahead::robot::kinematics {

enum class IkStatus {
  solved,         // within both tolerances
  best_effort,    // budget exhausted: closest configuration found, residuals reported
  invalid_input,  // seed of the wrong size, NaN/inf values, zero axis, bad options; see message
};

enum class IkGoalMode { full_pose, position_only, position_and_axis };

enum class IkSolverKind {
  dls,       // damped least-squares Newton attempts only
  nlopt,     // NLopt SLSQP attempts only
  combined,  // both, interleaved (default): most attempts DLS, every fourth SLSQP
};

struct IkOptions {
  double position_tolerance = 1e-5;     // m
  double orientation_tolerance = 1e-5;  // rad
  std::chrono::duration<double> time_budget = std::chrono::milliseconds(5);
  IkGoalMode mode = IkGoalMode::full_pose;
  Eigen::Vector3d tool_axis = Eigen::Vector3d::UnitZ();        // tip frame, axis mode only
  Eigen::Vector3d axis_direction = -Eigen::Vector3d::UnitZ();  // base frame, axis mode only
  IkSolverKind solver = IkSolverKind::combined;
  std::uint32_t random_seed = 42;
  int max_attempts = 0;  // 0: until the time budget ends; > 0 also stops after that many
};

struct IkResult {
  IkStatus status = IkStatus::invalid_input;
  Eigen::VectorXd joints;          // inside the limits; the seed when the input was invalid
  double position_error = 0.0;     // m
  double orientation_error = 0.0;  // rad
  int iterations = 0;              // Newton iterations plus NLopt evaluations, all attempts
  int attempts = 0;                // restarts used (1 = solved from the seed)
  std::chrono::duration<double> time{0.0};
  std::string message;  // why the input was invalid, empty otherwise
};

const char* to_string(IkStatus status);
const char* to_string(IkGoalMode mode);
const char* to_string(IkSolverKind kind);

class IkSolver {
 public:
  // Keeps a reference to the model: the model must outlive the solver.
  explicit IkSolver(const ChainModel& model);
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  // seed: joint_count() values (any values; wrapped into the limits). In position_only and
  // position_and_axis modes only the relevant parts of target are used.
  IkResult solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& target,
                 const IkOptions& options = {});

  const ChainModel& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookahead::robot::kinematics
