// Thesis coordinate conversions: cylindrical <-> Cartesian, joint angles <-> thesis degrees
// (180 = stretched) <-> servo ticks.
#include <gtest/gtest.h>

#include <numbers>

#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "lookahead/robot/kinematics/thesis_coordinates.hpp"
#include "test_arms.hpp"

namespace lookahead::robot::kinematics {
namespace {

TEST(ThesisCoordinates, CylindricalAndCartesian) {
  const Eigen::Vector3d p = cartesian_from_cylindrical({std::numbers::pi / 2, 0.3, 0.14});
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(p.z(), 0.14);
  const CylindricalPoint c = cylindrical_from_cartesian({-0.2, -0.2, 0.05});
  EXPECT_NEAR(c.angle, -3.0 * std::numbers::pi / 4.0, 1e-12);
  EXPECT_NEAR(c.radius, std::sqrt(0.08), 1e-12);
  EXPECT_DOUBLE_EQ(c.height, 0.05);
  EXPECT_DOUBLE_EQ(cylindrical_from_cartesian({-1.0, 0.0, 0.0}).angle, std::numbers::pi);
  EXPECT_DOUBLE_EQ(cylindrical_from_cartesian({0.0, 0.0, 0.4}).radius, 0.0);
  for (double angle : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) {
    const CylindricalPoint back =
        cylindrical_from_cartesian(cartesian_from_cylindrical({angle, 0.25, -0.1}));
    EXPECT_NEAR(back.angle, angle, 1e-12);
    EXPECT_NEAR(back.radius, 0.25, 1e-12);
    EXPECT_NEAR(back.height, -0.1, 1e-12);
  }
}

TEST(ThesisCoordinates, CylindricalMatchesTheWaist) {
  // Turning the waist of the thesis arm by an angle turns the cylindrical angle by as much.
  const ChainModel arm = testing::thesis_arm();
  Eigen::VectorXd q(5);
  q << 0.0, 1.0, 0.4, 0.2, 0.0;
  const CylindricalPoint base =
      cylindrical_from_cartesian(forward_kinematics(arm, q).translation());
  q[0] = 1.2;
  const CylindricalPoint turned =
      cylindrical_from_cartesian(forward_kinematics(arm, q).translation());
  EXPECT_NEAR(turned.angle - base.angle, 1.2, 1e-12);
  EXPECT_NEAR(turned.radius, base.radius, 1e-12);
  EXPECT_NEAR(turned.height, base.height, 1e-12);
}

TEST(ThesisCoordinates, JointDegreesWith180Stretched) {
  EXPECT_DOUBLE_EQ(thesis_degrees_from_joint(0.0), 180.0);
  EXPECT_DOUBLE_EQ(thesis_degrees_from_joint(-std::numbers::pi), 0.0);  // folded in on itself
  EXPECT_NEAR(thesis_degrees_from_joint(std::numbers::pi / 2), 270.0, 1e-12);
  EXPECT_NEAR(thesis_degrees_from_joint(std::numbers::pi / 2 + 2 * std::numbers::pi), 270.0,
              1e-9);  // continuous waist
  EXPECT_NEAR(thesis_degrees_from_joint(-std::numbers::pi / 2 - 4 * std::numbers::pi), 90.0, 1e-9);
  EXPECT_DOUBLE_EQ(joint_from_thesis_degrees(180.0), 0.0);
  EXPECT_DOUBLE_EQ(joint_from_thesis_degrees(360.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(joint_from_thesis_degrees(0.0), -std::numbers::pi);
  EXPECT_THROW(joint_from_thesis_degrees(-1.0), std::out_of_range);
  EXPECT_THROW(joint_from_thesis_degrees(360.5), std::out_of_range);
  EXPECT_THROW(joint_from_thesis_degrees(std::numeric_limits<double>::quiet_NaN()),
               std::out_of_range);
  Eigen::VectorXd q(3);
  q << -0.5, 0.0, 1.5;
  const Eigen::VectorXd degrees = thesis_degrees_from_joints(q);
  EXPECT_TRUE(joints_from_thesis_degrees(degrees).isApprox(q, 1e-12));
}

TEST(ThesisCoordinates, ServoTicks) {
  const ServoScale mx;  // 4096 per turn, stretched at 2048
  EXPECT_EQ(servo_ticks_from_joint(0.0, mx), 2048);
  EXPECT_EQ(servo_ticks_from_joint(std::numbers::pi / 2, mx), 3072);
  EXPECT_EQ(servo_ticks_from_joint(-std::numbers::pi, mx), 0);
  EXPECT_THROW(servo_ticks_from_joint(std::numbers::pi, mx), std::out_of_range);  // 4096 > 4095
  EXPECT_NEAR(joint_from_servo_ticks(1024, mx), -std::numbers::pi / 2, 1e-12);
  EXPECT_THROW(joint_from_servo_ticks(5000, mx), std::out_of_range);
  // Thesis degrees and ticks agree: 0-360 degrees over 0-4096 ticks.
  EXPECT_NEAR(thesis_degrees_from_joint(joint_from_servo_ticks(1000, mx)), 1000.0 * 360 / 4096,
              1e-9);
  ServoScale ax;  // AX-18A: 1024 ticks over 300 degrees, mounted reversed
  ax.ticks_per_revolution = 1024.0 * 360.0 / 300.0;
  ax.stretched_ticks = 512.0;
  ax.max_ticks = 1023;
  ax.direction = -1;
  EXPECT_EQ(servo_ticks_from_joint(0.0, ax), 512);
  EXPECT_EQ(servo_ticks_from_joint(150.0 * std::numbers::pi / 180.0, ax), 0);
  EXPECT_THROW(servo_ticks_from_joint(-151.0 * std::numbers::pi / 180.0, ax), std::out_of_range);
  for (std::int32_t ticks : {0, 100, 512, 777, 1023}) {
    EXPECT_EQ(servo_ticks_from_joint(joint_from_servo_ticks(ticks, ax), ax), ticks);
  }
  ServoScale broken;
  broken.ticks_per_revolution = 0.0;
  EXPECT_THROW(servo_ticks_from_joint(0.0, broken), std::out_of_range);
}

}  // namespace
}  // namespace lookahead::robot::kinematics
