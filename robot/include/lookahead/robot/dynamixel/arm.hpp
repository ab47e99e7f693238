#pragma once
// The arm driver: all servos of one daisy chain, driven in joint angles (rad) from an
// ArmConfig. It is what the executor's skills call, on real hardware or on the simulator's
// pseudo-terminal alike.
//
//   Arm arm{load_arm_config(path)};      // opens config.port at config.baud
//   arm.initialise();                    // ping, check models, PID/compliance, limits, torque on
//   auto result = arm.move_and_wait({0, 0.3, -0.5, 0.2, 0, 0.6, 0.6}, 5.0, 0.02);
//   auto grasp = arm.close_gripper(2.0); // GraspStatus::Grasped when the fingers stall
//
// One Arm per serial line, used from one thread at a time.
//
// Safety rules kept here rather than in callers:
//   - a goal outside a joint's configured limits throws OutOfRange before anything is sent;
//   - all goals of one command go out in a single SYNC_WRITE;
//   - a servo alarm (overheating, overload, input voltage) or a lost servo (timeout after the
//     bus retries) is fatal: torque is switched off on every servo (broadcast) and the error is
//     rethrown; emergency_stop() does the same on request.
//
// Exceptions: DynamixelError, as above; shutdown paths never throw.

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/bus.hpp"
#include "lookahead/robot/dynamixel/servo.hpp"

namespace lookahead::robot::dynamixel {

struct JointState {
  std::vector<double> position;  // rad, joint frame, config order
  std::vector<double> velocity;  // rad/s
  std::vector<double> load;      // fraction of max torque, signed in the joint's direction
};

enum class MoveStatus { Reached, Timeout };
struct MoveResult {
  MoveStatus status = MoveStatus::Timeout;
  double elapsed = 0;    // s
  double max_error = 0;  // rad, largest |goal - present| at the end
  JointState final_state;
};

enum class GraspStatus { Grasped, ClosedEmpty, Opened, Timeout };
struct GraspResult {
  GraspStatus status = GraspStatus::Timeout;
  double elapsed = 0;
  std::vector<double> finger_load;  // fractions at the end
};

std::string_view to_string(MoveStatus status);
std::string_view to_string(GraspStatus status);

class Arm {
 public:
  // Opens config.port at config.baud as a SerialPort.
  explicit Arm(ArmConfig config);
  // Uses the given transport (a test's, or one opened elsewhere).
  Arm(ArmConfig config, std::unique_ptr<Transport> transport);
  ~Arm();
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  const ArmConfig& config() const { return config_; }
  Bus& bus() { return bus_; }
  Servo servo(std::size_t joint) {
    return Servo{bus_, config_.joints.at(joint).id, config_.joints.at(joint).model};
  }
  std::size_t joint_count() const { return config_.joints.size(); }

  // Pings every joint (throws Timeout naming the missing ones), checks model numbers, writes
  // angle limits (EEPROM, only when different), PID or compliance, torque limits and moving
  // speeds, then enables torque.
  void initialise();

  // Present position, speed and load of every joint: one BULK_READ for the MX joints, one
  // READ for each AX joint (AX servos have no BULK_READ).
  JointState read_state();

  // Goals for every joint (config order), or for some joints by name.
  void command(const std::vector<double>& goals);
  void command(const std::map<std::string, double>& goals);

  // Commands and polls until every commanded joint is within `tolerance` rad, or `timeout` s.
  MoveResult move_and_wait(const std::vector<double>& goals, double timeout, double tolerance);
  MoveResult move_and_wait(const std::map<std::string, double>& goals, double timeout,
                           double tolerance);

  GraspResult open_gripper(double timeout);
  // Closes until every finger stalls at its torque limit (Grasped) or reaches the closed
  // position (ClosedEmpty).
  GraspResult close_gripper(double timeout);

  void set_pid(std::size_t joint, const PidGains& gains);
  PidGains pid(std::size_t joint);

  // Torque off on every servo, best effort, never throws.
  void emergency_stop() noexcept;
  bool stopped() const { return stopped_; }

 private:
  void check_goal(std::size_t joint, double q) const;
  void send_goals(const std::vector<std::pair<std::size_t, double>>& goals);
  MoveResult wait_for(const std::vector<std::pair<std::size_t, double>>& goals, double timeout,
                      double tolerance);
  void check_alarms(std::size_t joint);
  template <typename F>
  auto guarded(F&& operation) -> decltype(operation());

  ArmConfig config_;
  std::unique_ptr<Transport> transport_;
  Bus bus_;
  bool stopped_ = false;
  bool initialised_ = false;
};

}  // namespace lookahead::robot::dynamixel
