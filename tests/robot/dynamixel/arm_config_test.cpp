// The arm configuration file: the thesis arm's file and the errors of bad files.
#include <gtest/gtest.h>

#include <numbers>

#include "../../angles.hpp"
#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/simulator.hpp"

namespace dxl = lookahead::robot::dynamixel;

namespace {

using lookahead::testing::kDeg;

std::string config_error(const std::string& json) {
  try {
    dxl::parse_arm_config(json, "test.json");
  } catch (const dxl::DynamixelError& e) {
    EXPECT_EQ(e.kind(), dxl::ErrorKind::Config);
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << json;
  return "";
}

std::string one_joint(const std::string& fields) {
  return R"({"joints": [{"name": "j", "id": 1, "model": "MX-28", "min_deg": -90, "max_deg": 90)" +
         fields + "}]}";
}

}  // namespace

TEST(DynamixelArmConfig, ThesisArmFile) {
  const dxl::ArmConfig config =
      dxl::load_arm_config(LOOKAHEAD_SOURCE_DIR "/robot/config/thesis_arm.json");
  EXPECT_EQ(config.baud, 1000000);
  ASSERT_EQ(config.joints.size(), 7u);
  const char* names[] = {"waist",          "shoulder",    "upper_elbow", "lower_elbow",
                         "wrist_rotation", "finger_left", "finger_right"};
  const char* urdf[] = {"waist_joint",       "shoulder_joint", "upper_elbow_joint",
                        "lower_elbow_joint", "wrist_joint",    "left_finger_joint",
                        "right_finger_joint"};
  const dxl::Model models[] = {dxl::Model::MX28, dxl::Model::MX106, dxl::Model::MX106,
                               dxl::Model::MX64, dxl::Model::MX64,  dxl::Model::AX18A,
                               dxl::Model::AX18A};
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(config.joints[k].name, names[k]);
    EXPECT_EQ(config.joints[k].urdf_joint, urdf[k]);
    EXPECT_EQ(config.joints[k].id, k + 1);
    EXPECT_EQ(config.joints[k].model, models[k]);
    EXPECT_EQ(config.joints[k].pid.has_value(), k < 5);
    EXPECT_EQ(config.joint_index(urdf[k]), k);
  }
  EXPECT_DOUBLE_EQ(config.joints[1].pid->kp, 4.0);
  EXPECT_DOUBLE_EQ(config.joints[1].pid->ki, 4.9);
  EXPECT_NEAR(config.joints[1].max_position, 90 * kDeg, 1e-12);
  EXPECT_EQ(config.joints[6].direction, -1);
  ASSERT_TRUE(config.gripper);
  EXPECT_EQ(config.gripper->joints.size(), 2u);
  // Joint angle 0 is the servo's centre; the mirrored finger turns the other way.
  EXPECT_NEAR(dxl::joint_to_servo_radians(config.joints[2], 0.0), std::numbers::pi, 1e-12);
  EXPECT_NEAR(dxl::joint_to_servo_radians(config.joints[6], 0.1), 150 * kDeg - 0.1, 1e-12);
  EXPECT_NEAR(dxl::servo_to_joint_radians(config.joints[6], 150 * kDeg - 0.1), 0.1, 1e-12);
  // The simulator built from it matches the thesis chain.
  const dxl::SimulatorConfig sim = dxl::SimulatorConfig::from_arm(config);
  ASSERT_EQ(sim.servos.size(), 7u);
  EXPECT_EQ(sim.servos[3].model, dxl::Model::MX64);
  EXPECT_EQ(sim.servos[3].baud_register, 1);
  EXPECT_EQ(sim.servos[5].initial_position, 512);
}

TEST(DynamixelArmConfig, ObjectsForTheSimulatorFaceTheClosingDirection) {
  const std::string json = R"({"joints": [
      {"name": "finger_left", "id": 6, "model": "AX-18A", "min_deg": -11, "max_deg": 45},
      {"name": "finger_right", "id": 7, "model": "AX-18A", "direction": -1, "min_deg": -11, "max_deg": 45}],
    "gripper": {"joints": ["finger_left", "finger_right"], "open_deg": [40, 40], "closed_deg": [-10, -10]},
    "simulation": {"objects": [{"joint": "finger_left", "blocked_at_deg": 10},
                               {"joint": "finger_right", "blocked_at_deg": 10}],
                   "initial_deg": {"finger_left": 40}}})";
  const dxl::SimulatorConfig sim = dxl::SimulatorConfig::from_arm(dxl::parse_arm_config(json));
  EXPECT_EQ(sim.servos[0].blocked_direction, -1);  // closing = decreasing ticks
  EXPECT_EQ(sim.servos[1].blocked_direction, +1);  // mirrored
  EXPECT_EQ(sim.servos[0].blocked_at, dxl::radians_to_ticks(dxl::Model::AX18A, 160 * kDeg));
  EXPECT_EQ(sim.servos[0].initial_position, dxl::radians_to_ticks(dxl::Model::AX18A, 190 * kDeg));
}

TEST(DynamixelArmConfig, BadFilesNameTheField) {
  EXPECT_NE(config_error("{").find("test.json: invalid JSON at line 1, column 2"), std::string::npos);
  EXPECT_NE(config_error(R"({"port": "x"})").find("missing \"joints\""), std::string::npos);
  EXPECT_NE(
      config_error(
          R"({"joints": [{"name": "j", "id": 1, "model": "MX-29", "min_deg": 0, "max_deg": 1}]})")
          .find("joints[0].model: unknown model 'MX-29'"),
      std::string::npos);
  EXPECT_NE(config_error(one_joint(R"(, "id": 300)")).find("joints[0]"), std::string::npos);
  EXPECT_NE(config_error(one_joint(R"(, "direction": 0)")).find("direction"), std::string::npos);
  EXPECT_NE(config_error(one_joint(R"(, "pid": {"kp": 40, "ki": 0})")).find("pid"),
            std::string::npos);
  EXPECT_NE(config_error(one_joint(R"(, "torque_limit": 1.5)")).find("torque_limit"),
            std::string::npos);
  EXPECT_NE(config_error(one_joint(R"(, "moving_speed_rpm": 500)")).find("moving_speed_rpm"),
            std::string::npos);
  // MX-28 centred at 2048 covers -180..180 deg; 200 deg does not fit.
  EXPECT_NE(
      config_error(
          R"({"joints": [{"name": "j", "id": 1, "model": "MX-28", "min_deg": 0, "max_deg": 200}]})")
          .find("maps outside"),
      std::string::npos);
  EXPECT_NE(
      config_error(
          R"({"joints": [{"name": "f", "id": 6, "model": "AX-18A", "min_deg": 0, "max_deg": 10,
                                         "pid": {"kp": 1, "ki": 0}}]})")
          .find("compliance, not PID"),
      std::string::npos);
  EXPECT_NE(config_error(
                R"({"joints": [{"name": "a", "id": 1, "model": "MX-28", "min_deg": 0, "max_deg": 1},
                                        {"name": "b", "id": 1, "model": "MX-28", "min_deg": 0, "max_deg": 1}]})")
                .find("used twice"),
            std::string::npos);
  EXPECT_NE(config_error(one_joint("").substr(0, one_joint("").size() - 1) +
                         R"(, "gripper": {"joints": ["j"], "open_deg": [100], "closed_deg": [0]}})")
                .find("outside its limits"),
            std::string::npos);
  EXPECT_THROW(dxl::load_arm_config("/nonexistent/arm.json"), dxl::DynamixelError);
}

TEST(DynamixelArmConfig, NumbersBeyondDoubleNameTheFileAndField) {
  const std::string message = config_error(
      R"({"joints": [{"name": "j", "id": 1, "model": "MX-28", "min_deg": -1e400, "max_deg": 90}]})");
  EXPECT_NE(message.find("test.json: \"joints[0].min_deg\": number overflow"), std::string::npos)
      << message;
}

TEST(DynamixelArmConfig, DevicesAreRefusedWithoutReading) {
  for (const std::string path : {"/dev/zero", "/tmp"}) {
    try {
      dxl::load_arm_config(path);
      ADD_FAILURE() << path << " accepted";
    } catch (const dxl::DynamixelError& e) {
      EXPECT_EQ(e.kind(), dxl::ErrorKind::Config);
      EXPECT_NE(std::string(e.what()).find(path + ": not a regular file"), std::string::npos)
          << e.what();
    }
  }
}
