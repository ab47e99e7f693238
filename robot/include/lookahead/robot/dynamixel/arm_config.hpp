#pragma once
// The arm's configuration file (JSON, see robot/config/thesis_arm.json):
//
//   { "port": "/dev/ttyUSB0", "baud": 1000000,
//     "bus": { "retries": 2, "latency_ms": 20 },
//     "joints": [ { "name": "waist", "urdf_joint": "waist", "id": 1, "model": "MX-28",
//                   "direction": 1, "zero_ticks": 2048, "min_deg": -150, "max_deg": 150,
//                   "pid": { "kp": 4.0, "ki": 4.9, "kd": 0.0 }, "torque_limit": 1.0,
//                   "moving_speed_rpm": 15 }, ... ],
//     "gripper": { "joints": ["finger_left", "finger_right"], "open_deg": [40, 40],
//                  "closed_deg": [-15, -15], "grasp_load": 0.9 },
//     "simulation": { ... see simulator.hpp ... } }
//
// Joint angles q (radians, the URDF's) map to the servo frame as
//   servo_angle = angle(zero_ticks) + direction * q,
// so limits, goals and readings are all joint angles inside the program. Files use degrees,
// ticks and rpm, as the servo manuals do; load_arm_config converts them.
//
// Exceptions: load_arm_config throws DynamixelError(Config).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/robot/dynamixel/bus.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"

namespace lookahead::robot::dynamixel {

struct JointConfig {
  std::string name;        // the driver's name
  std::string urdf_joint;  // the joint in robot/urdf/thesis_arm.urdf
  std::uint8_t id = 1;
  Model model = Model::MX28;
  int direction = 1;  // +1 or -1
  std::uint16_t zero_ticks = 2048;
  double min_position = 0;             // rad, joint frame
  double max_position = 0;             // rad
  std::optional<PidGains> pid;         // MX
  std::uint8_t compliance_margin = 1;  // AX
  std::uint8_t compliance_slope = 32;  // AX
  double torque_limit = 1.0;           // fraction of max torque
  double moving_speed = 0.0;           // rad/s, 0 = servo maximum
};

struct GripperConfig {
  std::vector<std::string> joints;      // joint names
  std::vector<double> open_position;    // rad, per gripper joint
  std::vector<double> closed_position;  // rad, beyond contact so a held object stalls the fingers
  double grasp_load = 0.9;  // grasp when |load| >= grasp_load * torque_limit on every finger
};

// Simulated world for the simulator, in joint angles (rad).
struct SimulatedObject {
  std::string joint;
  double blocked_at = 0;  // rad: the finger stalls here while closing
};

struct SimulationConfig {
  std::vector<SimulatedObject> objects;
  std::vector<std::pair<std::string, double>> initial_positions;  // joint name, rad
  double voltage = 12.0;
  double ambient_temperature = 30.0;
  double heating_per_second = 1.5;  // degrees C per second at full load
  double cooling_time_constant = 120.0;
  std::optional<std::uint8_t> return_delay_time;  // raw, 2 us units; default: factory 250
  bool check_baud = true;                         // a servo only hears the line at its baud rate
  std::uint32_t seed = 1;
};

struct ArmConfig {
  std::string port = "/dev/ttyUSB0";
  double baud = 1000000;
  BusOptions bus;
  std::vector<JointConfig> joints;
  std::optional<GripperConfig> gripper;
  SimulationConfig simulation;

  // Index of a joint by driver or URDF name, or nullopt.
  std::optional<std::size_t> joint_index(const std::string& name) const;
};

// Throws DynamixelError(Config) naming the file and the offending field.
ArmConfig load_arm_config(const std::string& path);
ArmConfig parse_arm_config(const std::string& json_text, const std::string& origin = "<string>");

// Joint angle <-> servo-frame angle for a joint.
double joint_to_servo_radians(const JointConfig& joint, double q);
double servo_to_joint_radians(const JointConfig& joint, double servo_radians);

}  // namespace lookahead::robot::dynamixel
