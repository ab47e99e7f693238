// Forward kinematics against hand-computed poses and the Jacobian against finite differences.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "test_arms.hpp"

namespace lookahead::robot::kinematics {
namespace {

Eigen::VectorXd joints(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

TEST(ForwardKinematics, Ur5ZeroIsTheDhPose) {
  const ChainModel arm = testing::ur5();
  const Eigen::Isometry3d tip = forward_kinematics(arm, Eigen::VectorXd::Zero(6));
  // DH at zero: x = a2 + a3, y = -(d4 + d6), z = d1 - d5; frame 6 = Rx(pi/2).
  EXPECT_TRUE(tip.translation().isApprox(
      Eigen::Vector3d(-0.425 - 0.39225, -0.10915 - 0.0823, 0.089159 - 0.09465), 1e-12));
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  EXPECT_TRUE(tip.linear().isApprox(expected, 1e-12));
  // The base joint turns the whole arm about z.
  const Eigen::Isometry3d turned =
      forward_kinematics(arm, joints({std::numbers::pi / 2, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(turned.translation().isApprox(Eigen::Vector3d(0.19145, -0.81725, -0.005491), 1e-9));
}

TEST(ForwardKinematics, Ur5ShoulderLiftRaisesTheArm) {
  const ChainModel arm = testing::ur5();
  // shoulder_lift = -pi/2 turns the upper arm (DH x axis, pointing -x at zero) to point up.
  const Eigen::Isometry3d tip =
      forward_kinematics(arm, joints({0, -std::numbers::pi / 2, 0, 0, 0, 0}));
  // Exact: the wrist keeps its zero offsets, rotated by -pi/2 about the lift axis (world -y).
  EXPECT_NEAR(tip.translation().z(), 0.089159 + 0.81725, 1e-9);
  EXPECT_NEAR(tip.translation().x(), -0.09465, 1e-9);
  EXPECT_NEAR(tip.translation().y(), -0.19145, 1e-9);
}

TEST(ForwardKinematics, ThesisArmPoses) {
  const ChainModel arm = testing::thesis_arm();
  KinematicsWorkspace ws(arm);
  // Stretched straight up: 0.03 + 0.57 m, gripper (tip x axis) pointing up.
  Eigen::Isometry3d tip = forward_kinematics(arm, Eigen::VectorXd::Zero(5), ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0, 0, 0.60), 1e-12));
  EXPECT_TRUE((tip.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Shoulder forward by 90 degrees: arm horizontal along +x at shoulder height, identity
  // orientation (the thesis' "pointing along x").
  tip = forward_kinematics(arm, joints({0, std::numbers::pi / 2, 0, 0, 0}), ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.52, 0, 0.08), 1e-12));
  EXPECT_TRUE(tip.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  // Waist a quarter turn: the same pose about z.
  tip = forward_kinematics(arm, joints({std::numbers::pi / 2, std::numbers::pi / 2, 0, 0, 0}), ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0, 0.52, 0.08), 1e-12));
  // Upper elbow bent 90 degrees: upper arm up to z = 0.29, the rest horizontal.
  tip = forward_kinematics(arm, joints({0, 0, std::numbers::pi / 2, 0, 0}), ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.31, 0, 0.29), 1e-12));
  // The wrist only spins the gripper about its own axis.
  const Eigen::Isometry3d spun =
      forward_kinematics(arm, joints({0, 0, std::numbers::pi / 2, 0, 1.0}), ws);
  EXPECT_TRUE(spun.translation().isApprox(tip.translation(), 1e-12));
  EXPECT_TRUE((spun.linear().col(0)).isApprox(tip.linear().col(0), 1e-12));
  EXPECT_FALSE(spun.linear().isApprox(tip.linear(), 1e-3));
}

TEST(ForwardKinematics, IiwaPoses) {
  const ChainModel arm = testing::iiwa14();
  Eigen::Isometry3d tip = forward_kinematics(arm, Eigen::VectorXd::Zero(7));
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0, 0, 1.306), 1e-12));
  EXPECT_TRUE(tip.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  // Joint 2 (about world +y at zero) by +90 degrees lays the arm along +x at z = 0.36.
  tip = forward_kinematics(arm, joints({0, std::numbers::pi / 2, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.946, 0, 0.36), 1e-12));
}

TEST(ForwardKinematics, RejectsWrongSizes) {
  const ChainModel arm = testing::ur5();
  KinematicsWorkspace ws(arm);
  EXPECT_THROW(forward_kinematics(arm, Eigen::VectorXd::Zero(5), ws), std::invalid_argument);
  const ChainModel other = testing::ur5();
  EXPECT_THROW(forward_kinematics(other, Eigen::VectorXd::Zero(6), ws), std::invalid_argument);
}

// Central differences of the tip position and of the tip rotation (as a rotation vector).
void expect_jacobian_matches_finite_differences(const ChainModel& arm, std::uint32_t seed) {
  std::mt19937 rng(seed);
  KinematicsWorkspace ws(arm);
  Jacobian jacobian;
  const int n = arm.joint_count();
  for (int sample = 0; sample < 50; ++sample) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    geometric_jacobian(arm, q, ws, jacobian);
    ASSERT_EQ(jacobian.cols(), n);
    const Eigen::Isometry3d center = forward_kinematics(arm, q, ws);
    EXPECT_TRUE(center.translation().isApprox(ws.tip_position));
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::Isometry3d tp = forward_kinematics(arm, plus, ws);
      const Eigen::Isometry3d tm = forward_kinematics(arm, minus, ws);
      const Eigen::Vector3d linear = (tp.translation() - tm.translation()) / (2 * h);
      const Eigen::AngleAxisd delta(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d angular = delta.axis() * delta.angle() / (2 * h);
      EXPECT_LT((jacobian.col(j).head<3>() - linear).norm(), 1e-6) << "joint " << j;
      EXPECT_LT((jacobian.col(j).tail<3>() - angular).norm(), 1e-6) << "joint " << j;
    }
  }
}

TEST(GeometricJacobian, MatchesFiniteDifferencesOnAllArms) {
  expect_jacobian_matches_finite_differences(testing::ur5(), 1);
  expect_jacobian_matches_finite_differences(testing::iiwa14(), 2);
  expect_jacobian_matches_finite_differences(testing::thesis_arm(), 3);
}

TEST(GeometricJacobian, PrismaticAndGeneralAxes) {
  // A general (non-unit-direction) revolute axis and a prismatic joint.
  const char* xml = R"(<robot name="mixed">
    <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
    <joint name="r" type="revolute"><parent link="a"/><child link="b"/>
      <origin xyz="0.1 0 0.2" rpy="0.3 -0.2 0.1"/><axis xyz="1 1 0.5"/>
      <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="p" type="prismatic"><parent link="b"/><child link="c"/>
      <origin xyz="0 0.3 0"/><axis xyz="0 0 -1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="r2" type="revolute"><parent link="c"/><child link="d"/>
      <origin xyz="0 0 0.25"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  </robot>)";
  const ChainModel arm = load_chain_from_string(xml, "a", "d");
  expect_jacobian_matches_finite_differences(arm, 4);
  // Prismatic: moving the slide by s moves the tip by s along the (rotated) -z axis.
  const Eigen::Isometry3d t0 = forward_kinematics(arm, joints({0.4, 0.0, 0.7}));
  const Eigen::Isometry3d t1 = forward_kinematics(arm, joints({0.4, 0.1, 0.7}));
  EXPECT_NEAR((t1.translation() - t0.translation()).norm(), 0.1, 1e-12);
}

}  // namespace
}  // namespace lookahead::robot::kinematics
