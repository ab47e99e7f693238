#include "lookahead/robot/dynamixel/arm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <thread>

#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/serial_port.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::robot::dynamixel {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollInterval = std::chrono::milliseconds(5);
constexpr double kFingerTolerance = 0.03;  // rad: "reached the closed position"
constexpr double kStallSpeed = 0.05;       // rad/s: below this a finger counts as stopped

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

std::string joint_label(const JointConfig& joint) {
  return "joint " + joint.name + " (ID " + std::to_string(joint.id) + ")";
}

std::uint16_t le16(const Bytes& bytes, std::size_t offset) {
  return static_cast<std::uint16_t>(bytes.at(offset) | (bytes.at(offset + 1) << 8));
}

using lookahead::support::seconds_since;

bool is_fatal(ErrorKind kind) {
  return kind == ErrorKind::Timeout || kind == ErrorKind::CorruptReply ||
         kind == ErrorKind::ServoAlarm || kind == ErrorKind::ServoRefused || kind == ErrorKind::Io;
}

}  // namespace

std::string_view to_string(MoveStatus status) {
  return status == MoveStatus::Reached ? "reached" : "timeout";
}

std::string_view to_string(GraspStatus status) {
  switch (status) {
    case GraspStatus::Grasped:
      return "grasped";
    case GraspStatus::ClosedEmpty:
      return "closed-empty";
    case GraspStatus::Opened:
      return "opened";
    case GraspStatus::Timeout:
      return "timeout";
  }
  return "unknown";
}

Arm::Arm(ArmConfig config) : Arm(config, std::make_unique<SerialPort>(config.port, config.baud)) {}

Arm::Arm(ArmConfig config, std::unique_ptr<Transport> transport)
    : config_(std::move(config)),
      transport_(std::move(transport)),
      bus_(*transport_, config_.bus) {}

Arm::~Arm() = default;

template <typename F>
auto Arm::guarded(F&& operation) -> decltype(operation()) {
  try {
    return operation();
  } catch (const DynamixelError& error) {
    if (is_fatal(error.kind())) emergency_stop();
    throw;
  }
}

void Arm::check_alarms(std::size_t joint) {
  const JointConfig& j = config_.joints[joint];
  if (const std::uint8_t alarms = bus_.alarms(j.id)) {
    throw DynamixelError(ErrorKind::ServoAlarm, joint_label(j) + ": " + describe_errors(alarms),
                         j.id, alarms);
  }
}

void Arm::initialise() {
  guarded([&] {
    std::string missing;
    for (const JointConfig& joint : config_.joints) {
      if (!bus_.ping(joint.id)) missing += (missing.empty() ? "" : ", ") + joint_label(joint);
    }
    if (!missing.empty()) {
      throw DynamixelError(ErrorKind::Timeout, "no answer from " + missing);
    }
    for (std::size_t k = 0; k < config_.joints.size(); ++k) {
      const JointConfig& joint = config_.joints[k];
      Servo servo = this->servo(k);
      const std::uint16_t number = servo.read_raw(Register::ModelNumber);
      const auto model = model_from_number(number);
      if (model != joint.model) {
        throw DynamixelError(ErrorKind::Config,
                             joint_label(joint) + ": configured as " +
                                 std::string(to_string(joint.model)) +
                                 " but the servo reports model number " + std::to_string(number),
                             joint.id);
      }
      check_alarms(k);
      // Hardware angle limits = the configured joint limits, in the servo's frame.
      double a = joint_to_servo_radians(joint, joint.min_position);
      double b = joint_to_servo_radians(joint, joint.max_position);
      if (a > b) std::swap(a, b);
      const std::uint16_t cw = radians_to_ticks(joint.model, a);
      const std::uint16_t ccw = radians_to_ticks(joint.model, b);
      const Bytes limits =
          bus_.read(joint.id, register_info(joint.model, Register::CwAngleLimit).address, 4);
      if (le16(limits, 0) != cw || le16(limits, 2) != ccw) servo.set_angle_limits(a, b);
      if (joint.pid) servo.set_pid(*joint.pid);
      if (!model_info(joint.model).has_pid)
        servo.set_compliance(joint.compliance_margin, joint.compliance_slope);
      servo.set_torque_limit(joint.torque_limit);
      servo.set_moving_speed(joint.moving_speed);
      servo.set_torque_enabled(true);
      check_alarms(k);
    }
    stopped_ = false;
    initialised_ = true;
  });
}

JointState Arm::read_state() {
  return guarded([&] {
    JointState state;
    const std::size_t n = config_.joints.size();
    state.position.resize(n);
    state.velocity.resize(n);
    state.load.resize(n);
    std::vector<Bytes> raw(n);
    // MX joints in one BULK_READ (one request, one reply each); AX joints one READ each.
    std::vector<BulkReadEntry> bulk;
    std::vector<std::size_t> bulk_joints;
    for (std::size_t k = 0; k < n; ++k) {
      if (model_info(config_.joints[k].model).has_bulk_read) {
        bulk.push_back({config_.joints[k].id, 36, 6});
        bulk_joints.push_back(k);
      }
    }
    if (bulk.size() < 2) {
      bulk.clear();
      bulk_joints.clear();
    }
    if (!bulk.empty()) {
      auto results = bus_.bulk_read(bulk);
      for (std::size_t b = 0; b < bulk.size(); ++b)
        raw[bulk_joints[b]] = std::move(results[b].data);
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (raw[k].empty()) raw[k] = bus_.read(config_.joints[k].id, 36, 6);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const JointConfig& joint = config_.joints[k];
      check_alarms(k);
      state.position[k] =
          servo_to_joint_radians(joint, ticks_to_radians(joint.model, le16(raw[k], 0)));
      state.velocity[k] = joint.direction * present_speed_to_radians(joint.model, le16(raw[k], 2));
      state.load[k] = joint.direction * present_load_to_fraction(le16(raw[k], 4));
    }
    return state;
  });
}

void Arm::check_goal(std::size_t joint, double q) const {
  const JointConfig& j = config_.joints.at(joint);
  if (!std::isfinite(q) || q < j.min_position - 1e-9 || q > j.max_position + 1e-9) {
    std::ostringstream text;
    text << joint_label(j) << ": goal " << degrees(q) << " deg outside the configured limits "
         << degrees(j.min_position) << ".." << degrees(j.max_position) << " deg";
    throw DynamixelError(ErrorKind::OutOfRange, text.str(), j.id);
  }
}

void Arm::send_goals(const std::vector<std::pair<std::size_t, double>>& goals) {
  if (stopped_) {
    throw DynamixelError(ErrorKind::Stopped, "the arm is emergency-stopped; initialise() it again");
  }
  std::vector<SyncWriteEntry> entries;
  for (const auto& [joint, q] : goals) {
    check_goal(joint, q);
    const JointConfig& j = config_.joints[joint];
    const std::uint16_t ticks = radians_to_ticks(j.model, joint_to_servo_radians(j, q));
    entries.push_back(
        {j.id, {static_cast<std::uint8_t>(ticks & 0xFF), static_cast<std::uint8_t>(ticks >> 8)}});
  }
  guarded([&] { bus_.sync_write(30, 2, entries); });
}

namespace {
std::vector<std::pair<std::size_t, double>> all_goals(const ArmConfig& config,
                                                      const std::vector<double>& goals) {
  if (goals.size() != config.joints.size()) {
    throw DynamixelError(ErrorKind::OutOfRange, "expected " + std::to_string(config.joints.size()) +
                                                    " joint goals, got " +
                                                    std::to_string(goals.size()));
  }
  std::vector<std::pair<std::size_t, double>> out;
  for (std::size_t k = 0; k < goals.size(); ++k) out.emplace_back(k, goals[k]);
  return out;
}

std::vector<std::pair<std::size_t, double>> named_goals(
    const ArmConfig& config, const std::map<std::string, double>& goals) {
  std::vector<std::pair<std::size_t, double>> out;
  for (const auto& [name, q] : goals) {
    const auto index = config.joint_index(name);
    if (!index) throw DynamixelError(ErrorKind::Config, "no joint named '" + name + "'");
    out.emplace_back(*index, q);
  }
  return out;
}
}  // namespace

void Arm::command(const std::vector<double>& goals) {
  send_goals(all_goals(config_, goals));
}
void Arm::command(const std::map<std::string, double>& goals) {
  send_goals(named_goals(config_, goals));
}

MoveResult Arm::wait_for(const std::vector<std::pair<std::size_t, double>>& goals, double timeout,
                         double tolerance) {
  const auto start = Clock::now();
  MoveResult result;
  for (;;) {
    result.final_state = read_state();
    result.max_error = 0;
    for (const auto& [joint, q] : goals) {
      result.max_error =
          std::max(result.max_error, std::abs(result.final_state.position[joint] - q));
    }
    result.elapsed = seconds_since(start);
    if (result.max_error <= tolerance) {
      result.status = MoveStatus::Reached;
      return result;
    }
    if (result.elapsed >= timeout) {
      result.status = MoveStatus::Timeout;
      return result;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

MoveResult Arm::move_and_wait(const std::vector<double>& goals, double timeout, double tolerance) {
  const auto list = all_goals(config_, goals);
  send_goals(list);
  return wait_for(list, timeout, tolerance);
}

MoveResult Arm::move_and_wait(const std::map<std::string, double>& goals, double timeout,
                              double tolerance) {
  const auto list = named_goals(config_, goals);
  send_goals(list);
  return wait_for(list, timeout, tolerance);
}

GraspResult Arm::open_gripper(double timeout) {
  if (!config_.gripper)
    throw DynamixelError(ErrorKind::Unsupported, "the configuration has no gripper");
  const GripperConfig& g = *config_.gripper;
  std::map<std::string, double> goals;
  for (std::size_t k = 0; k < g.joints.size(); ++k) goals[g.joints[k]] = g.open_position[k];
  const MoveResult move = move_and_wait(goals, timeout, kFingerTolerance);
  GraspResult result;
  result.status = move.status == MoveStatus::Reached ? GraspStatus::Opened : GraspStatus::Timeout;
  result.elapsed = move.elapsed;
  for (const std::string& name : g.joints)
    result.finger_load.push_back(move.final_state.load[*config_.joint_index(name)]);
  return result;
}

GraspResult Arm::close_gripper(double timeout) {
  if (!config_.gripper)
    throw DynamixelError(ErrorKind::Unsupported, "the configuration has no gripper");
  const GripperConfig& g = *config_.gripper;
  std::vector<std::pair<std::size_t, double>> goals;
  for (std::size_t k = 0; k < g.joints.size(); ++k)
    goals.emplace_back(*config_.joint_index(g.joints[k]), g.closed_position[k]);
  send_goals(goals);
  const auto start = Clock::now();
  GraspResult result;
  for (;;) {
    const JointState state = read_state();
    result.finger_load.clear();
    std::size_t stalled = 0;
    std::size_t closed = 0;
    for (const auto& [joint, q] : goals) {
      const double load = state.load[joint];
      result.finger_load.push_back(load);
      // Section 4.2.1: held when the present load reaches the torque limit.
      const double threshold = g.grasp_load * config_.joints[joint].torque_limit;
      if (std::abs(state.position[joint] - q) <= kFingerTolerance) {
        ++closed;
      } else if (std::abs(load) >= threshold && std::abs(state.velocity[joint]) <= kStallSpeed) {
        ++stalled;
      }
    }
    result.elapsed = seconds_since(start);
    if (stalled > 0 && stalled + closed == goals.size()) {
      result.status = GraspStatus::Grasped;
      return result;
    }
    if (closed == goals.size()) {
      result.status = GraspStatus::ClosedEmpty;
      return result;
    }
    if (result.elapsed >= timeout) {
      result.status = GraspStatus::Timeout;
      return result;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

void Arm::set_pid(std::size_t joint, const PidGains& gains) {
  guarded([&] { servo(joint).set_pid(gains); });
}

PidGains Arm::pid(std::size_t joint) {
  return guarded([&] { return servo(joint).pid(); });
}

void Arm::emergency_stop() noexcept {
  stopped_ = true;
  const std::uint8_t off[] = {0};
  // Broadcast twice: no status packet confirms a broadcast, so a repeat covers a lost packet.
  for (int k = 0; k < 2; ++k) {
    try {
      bus_.write(kBroadcastId, 24, off);
    } catch (...) {
      // Best effort: the transport itself may be what failed.
    }
  }
}

}  // namespace lookahead::robot::dynamixel
