// IK round trips on a few hundred reachable poses per arm, goal modes, both solvers,
// determinism, seeds outside the limits, unreachable and malformed targets.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "lookahead/robot/kinematics/ik_solver.hpp"
#include "test_arms.hpp"

namespace lookahead::robot::kinematics {
namespace {

Eigen::VectorXd random_joints(const ChainModel& arm, std::mt19937& rng) {
  Eigen::VectorXd q(arm.joint_count());
  for (int i = 0; i < arm.joint_count(); ++i) {
    const ChainJoint& joint = arm.joints()[static_cast<std::size_t>(i)];
    const double lo = joint.bounded() ? joint.lower : -std::numbers::pi;
    const double hi = joint.bounded() ? joint.upper : std::numbers::pi;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// The test machine is shared (and sanitizer builds are slow): a generous budget, with the
// search stopped by attempts instead, keeps the tests about correctness; the 5 ms protocol is
// measured by `robot ik-bench`.
IkOptions test_options(IkGoalMode mode = IkGoalMode::full_pose) {
  IkOptions options;
  options.mode = mode;
  options.time_budget = std::chrono::seconds(5);
  options.max_attempts = 2000;
  return options;
}

// Solves `count` FK poses of random joints from the middle of the limits and checks each
// answer independently with forward kinematics.
void expect_round_trips(const ChainModel& arm, IkOptions options, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  IkSolver solver(arm);
  KinematicsWorkspace ws(arm);
  const Eigen::VectorXd start = arm.middle_configuration();
  int solved = 0;
  for (int sample = 0; sample < count; ++sample) {
    const Eigen::VectorXd q = random_joints(arm, rng);
    const Eigen::Isometry3d target = forward_kinematics(arm, q, ws);
    if (options.mode == IkGoalMode::position_and_axis) {
      options.axis_direction = target.linear() * options.tool_axis;
    }
    options.random_seed = static_cast<std::uint32_t>(sample);
    const IkResult result = solver.solve(start, target, options);
    ASSERT_EQ(result.joints.size(), arm.joint_count());
    EXPECT_TRUE(arm.within_limits(result.joints)) << "sample " << sample;
    const Eigen::Isometry3d reached = forward_kinematics(arm, result.joints, ws);
    const double position_error = (reached.translation() - target.translation()).norm();
    EXPECT_NEAR(position_error, result.position_error, 1e-12);
    if (result.status != IkStatus::solved) {
      ADD_FAILURE() << "sample " << sample << " not solved: " << result.position_error << " m, "
                    << result.orientation_error << " rad after " << result.attempts << " attempts";
      continue;
    }
    ++solved;
    EXPECT_LE(position_error, options.position_tolerance);
    if (options.mode == IkGoalMode::full_pose) {
      const double angle =
          Eigen::AngleAxisd(target.linear() * reached.linear().transpose()).angle();
      EXPECT_LE(angle, options.orientation_tolerance) << "sample " << sample;
      EXPECT_NEAR(angle, result.orientation_error, 1e-9);
    } else if (options.mode == IkGoalMode::position_and_axis) {
      const Eigen::Vector3d axis = reached.linear() * options.tool_axis;
      const double angle =
          std::atan2(axis.cross(options.axis_direction).norm(), axis.dot(options.axis_direction));
      EXPECT_LE(angle, options.orientation_tolerance) << "sample " << sample;
    }
    EXPECT_GT(result.iterations, 0);
    EXPECT_GE(result.attempts, 1);
  }
  EXPECT_EQ(solved, count);
}

TEST(IkSolver, Ur5FullPoseRoundTrips) {
  expect_round_trips(testing::ur5(), test_options(), 300, 11);
}

TEST(IkSolver, IiwaFullPoseRoundTrips) {
  expect_round_trips(testing::iiwa14(), test_options(), 300, 12);
}

TEST(IkSolver, ThesisArmPositionAndAxisRoundTrips) {
  IkOptions options = test_options(IkGoalMode::position_and_axis);
  options.tool_axis = Eigen::Vector3d::UnitX();  // the gripper's approach axis
  expect_round_trips(testing::thesis_arm(), options, 300, 13);
}

TEST(IkSolver, ThesisArmFullPoseRoundTrips) {
  expect_round_trips(testing::thesis_arm(), test_options(), 200, 14);
}

TEST(IkSolver, PositionOnlyRoundTrips) {
  expect_round_trips(testing::iiwa14(), test_options(IkGoalMode::position_only), 100, 15);
  expect_round_trips(testing::thesis_arm(), test_options(IkGoalMode::position_only), 100, 16);
}

TEST(IkSolver, EachSolverAloneSolves) {
  for (IkSolverKind kind : {IkSolverKind::dls, IkSolverKind::nlopt}) {
    SCOPED_TRACE(to_string(kind));
    IkOptions options = test_options();
    options.solver = kind;
    expect_round_trips(testing::ur5(), options, 100, 17);
    expect_round_trips(testing::iiwa14(), options, 100, 18);
  }
}

TEST(IkSolver, ThesisFigure43PoseIsReachable) {
  // Gripper tip at x = 0.50 m, z = 0.14 m, pointing along x (identity rotation), Fig. 4.3.
  const ChainModel arm = testing::thesis_arm();
  IkSolver solver(arm);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.50, 0.0, 0.14);
  const IkResult result = solver.solve(arm.middle_configuration(), target, test_options());
  ASSERT_EQ(result.status, IkStatus::solved) << result.position_error;
  const Eigen::Isometry3d reached = forward_kinematics(arm, result.joints);
  EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-5);
  EXPECT_TRUE(reached.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-4));
  // And "gripper pointing down" above the table (Fig. 4.6's kind of goal) in axis mode.
  IkOptions down = test_options(IkGoalMode::position_and_axis);
  down.tool_axis = Eigen::Vector3d::UnitX();
  down.axis_direction = -Eigen::Vector3d::UnitZ();
  target.translation() = Eigen::Vector3d(0.25, 0.10, 0.05);
  const IkResult pointing = solver.solve(arm.middle_configuration(), target, down);
  ASSERT_EQ(pointing.status, IkStatus::solved);
  const Eigen::Isometry3d grasp = forward_kinematics(arm, pointing.joints);
  EXPECT_TRUE(
      (grasp.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-4));
}

TEST(IkSolver, DeterministicForASeed) {
  const ChainModel arm = testing::iiwa14();
  std::mt19937 rng(5);
  IkOptions options = test_options();
  options.max_attempts = 6;  // independent of the clock
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::Isometry3d target = forward_kinematics(arm, random_joints(arm, rng));
    IkSolver first(arm);
    IkSolver second(arm);
    options.random_seed = 1000 + static_cast<std::uint32_t>(sample);
    const IkResult a = first.solve(arm.middle_configuration(), target, options);
    const IkResult b = second.solve(arm.middle_configuration(), target, options);
    const IkResult c = first.solve(arm.middle_configuration(), target, options);  // reused
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.joints, b.joints);
    EXPECT_EQ(a.joints, c.joints);
  }
}

TEST(IkSolver, SeedsOutsideLimitsAreWrappedAndContinuousJointsUnbounded) {
  const ChainModel arm = testing::thesis_arm();
  IkSolver solver(arm);
  Eigen::VectorXd q(5);
  q << 2.5, 0.6, 0.8, -0.4, 0.3;
  const Eigen::Isometry3d target = forward_kinematics(arm, q);
  Eigen::VectorXd seed = q;
  seed[0] += 6.0 * std::numbers::pi;  // the continuous waist, three turns away
  seed[1] += 2.0;        // beyond the shoulder limit
  seed[4] -= 2.0 * std::numbers::pi;  // outside the wrist range by one turn
  const IkResult result = solver.solve(seed, target, test_options());
  ASSERT_EQ(result.status, IkStatus::solved);
  EXPECT_TRUE(arm.within_limits(result.joints));
  EXPECT_GE(result.joints[0], -std::numbers::pi);
  EXPECT_LT(result.joints[0], std::numbers::pi);
  // Starting from the exact answer (up to whole turns and one clamp) it stays close to it.
  Eigen::VectorXd exact_seed = q;
  exact_seed[0] -= 4.0 * std::numbers::pi;
  const IkResult from_exact = solver.solve(exact_seed, target, test_options());
  ASSERT_EQ(from_exact.status, IkStatus::solved);
  EXPECT_EQ(from_exact.attempts, 1);
  EXPECT_LT((from_exact.joints - q).norm(), 1e-4);
}

TEST(IkSolver, UnreachableTargetGivesBestEffortWithResidual) {
  const ChainModel arm = testing::ur5();
  IkSolver solver(arm);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);  // the UR5 reaches about 0.95 m
  IkOptions options = test_options();
  options.max_attempts = 60;  // deterministic: the residual must not depend on machine speed
  const IkResult result = solver.solve(arm.middle_configuration(), target, options);
  EXPECT_EQ(result.status, IkStatus::best_effort);
  EXPECT_TRUE(arm.within_limits(result.joints));
  EXPECT_TRUE(result.joints.allFinite());
  // The closest point of the workspace is about 2.0 - 0.95 m away; the residual says so.
  EXPECT_GT(result.position_error, 0.9);
  EXPECT_LT(result.position_error, 1.2);
  const Eigen::Isometry3d reached = forward_kinematics(arm, result.joints);
  EXPECT_NEAR((reached.translation() - target.translation()).norm(), result.position_error, 1e-12);
  EXPECT_EQ(result.attempts, 60);
  // With the 5 ms budget alone the search runs until the budget is spent.
  options.max_attempts = 0;
  options.time_budget = std::chrono::milliseconds(5);
  const IkResult timed = solver.solve(arm.middle_configuration(), target, options);
  EXPECT_EQ(timed.status, IkStatus::best_effort);
  EXPECT_TRUE(arm.within_limits(timed.joints));
  EXPECT_GE(timed.time.count(), 0.005);
  EXPECT_LT(timed.time.count(), 0.5);

  // A 5-DOF arm cannot hold an arbitrary 6-D pose: pointing down sideways-rolled far out.
  const ChainModel thesis = testing::thesis_arm();
  IkSolver thesis_solver(thesis);
  Eigen::Isometry3d side = Eigen::Isometry3d::Identity();
  side.translation() = Eigen::Vector3d(0.0, 0.35, 0.10);  // along +y but pointing along +x
  options.max_attempts = 20;
  const IkResult twisted = thesis_solver.solve(thesis.middle_configuration(), side, options);
  EXPECT_EQ(twisted.status, IkStatus::best_effort);
  EXPECT_GT(twisted.position_error + twisted.orientation_error, 1e-3);
}

TEST(IkSolver, InvalidInputs) {
  const ChainModel arm = testing::ur5();
  IkSolver solver(arm);
  const Eigen::Isometry3d target = forward_kinematics(arm, Eigen::VectorXd::Constant(6, 0.3));
  const Eigen::VectorXd seed = arm.middle_configuration();
  auto expect_invalid = [&](const Eigen::VectorXd& s, const Eigen::Isometry3d& t,
                            const IkOptions& o, const std::string& word) {
    const IkResult result = solver.solve(s, t, o);
    EXPECT_EQ(result.status, IkStatus::invalid_input);
    EXPECT_NE(result.message.find(word), std::string::npos) << result.message;
  };
  expect_invalid(Eigen::VectorXd::Zero(5), target, {}, "seed");
  Eigen::VectorXd nan_seed = seed;
  nan_seed[2] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(nan_seed, target, {}, "NaN");
  Eigen::Isometry3d bad = target;
  bad.translation().x() = std::numeric_limits<double>::infinity();
  expect_invalid(seed, bad, {}, "position");
  Eigen::Isometry3d skewed = target;
  skewed.linear() *= 2.0;
  expect_invalid(seed, skewed, {}, "rotation");
  IkOptions zero_axis;
  zero_axis.mode = IkGoalMode::position_and_axis;
  zero_axis.axis_direction = Eigen::Vector3d::Zero();
  expect_invalid(seed, target, zero_axis, "axis");
  IkOptions no_time;
  no_time.time_budget = std::chrono::duration<double>(0.0);
  expect_invalid(seed, target, no_time, "budget");
  IkOptions negative;
  negative.position_tolerance = -1.0;
  expect_invalid(seed, target, negative, "tolerance");
  // A skewed rotation is fine when only the position matters.
  IkOptions position_only = test_options(IkGoalMode::position_only);
  EXPECT_EQ(solver.solve(seed, skewed, position_only).status, IkStatus::solved);
}

}  // namespace
}  // namespace lookahead::robot::kinematics
