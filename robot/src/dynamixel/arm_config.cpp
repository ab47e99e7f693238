#include "lookahead/robot/dynamixel/arm_config.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include <nlohmann/json.hpp>

#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/support/input_file.hpp"
#include "lookahead/support/json_document.hpp"

namespace lookahead::robot::dynamixel {

namespace {

using nlohmann::json;

constexpr double kDegree = std::numbers::pi / 180.0;

struct Reader {
  std::string origin;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw DynamixelError(ErrorKind::Config, origin + ": " + where + ": " + what);
  }

  const json& field(const json& object, const std::string& where, const char* name) const {
    if (!object.is_object() || !object.contains(name))
      fail(where, std::string("missing \"") + name + "\"");
    return object.at(name);
  }

  double number(const json& object, const std::string& where, const char* name) const {
    const json& value = field(object, where, name);
    if (!value.is_number()) fail(where + "." + name, "expected a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) fail(where + "." + name, "expected a finite number");
    return number;
  }

  double number_or(const json& object, const std::string& where, const char* name,
                   double fallback) const {
    if (!object.is_object() || !object.contains(name)) return fallback;
    return number(object, where, name);
  }

  long integer(const json& object, const std::string& where, const char* name, long lo,
               long hi) const {
    const json& value = field(object, where, name);
    if (!value.is_number_integer()) fail(where + "." + name, "expected an integer");
    const long v = value.get<long>();
    if (v < lo || v > hi) {
      fail(where + "." + name,
           std::to_string(v) + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    return v;
  }

  long integer_or(const json& object, const std::string& where, const char* name, long lo, long hi,
                  long fallback) const {
    if (!object.is_object() || !object.contains(name)) return fallback;
    return integer(object, where, name, lo, hi);
  }

  std::string text(const json& object, const std::string& where, const char* name) const {
    const json& value = field(object, where, name);
    if (!value.is_string()) fail(where + "." + name, "expected a string");
    return value.get<std::string>();
  }
};

JointConfig parse_joint(const Reader& r, const json& j, const std::string& where) {
  JointConfig joint;
  joint.name = r.text(j, where, "name");
  joint.urdf_joint = j.contains("urdf_joint") ? r.text(j, where, "urdf_joint") : joint.name;
  joint.id = static_cast<std::uint8_t>(r.integer(j, where, "id", 0, kMaxId));
  const std::string model_name = r.text(j, where, "model");
  const auto model = model_from_string(model_name);
  if (!model)
    r.fail(where + ".model", "unknown model '" + model_name + "' (MX-28, MX-64, MX-106, AX-18A)");
  joint.model = *model;
  const ModelInfo& info = model_info(joint.model);
  joint.direction = static_cast<int>(r.integer_or(j, where, "direction", -1, 1, 1));
  if (joint.direction == 0) r.fail(where + ".direction", "must be 1 or -1");
  joint.zero_ticks = static_cast<std::uint16_t>(
      r.integer_or(j, where, "zero_ticks", 0, info.max_position, (info.max_position + 1) / 2));
  joint.min_position = r.number(j, where, "min_deg") * kDegree;
  joint.max_position = r.number(j, where, "max_deg") * kDegree;
  if (!(joint.min_position < joint.max_position)) r.fail(where, "min_deg must be below max_deg");
  for (double q : {joint.min_position, joint.max_position}) {
    const double servo = joint_to_servo_radians(joint, q);
    if (servo < 0 || servo > ticks_to_radians(joint.model, info.max_position) + 1e-9) {
      r.fail(where, "limit " + std::to_string(q / kDegree) + " deg maps outside the " +
                        std::string(info.name) + "'s range from zero_ticks " +
                        std::to_string(joint.zero_ticks));
    }
  }
  if (j.contains("pid")) {
    if (!info.has_pid) r.fail(where + ".pid", std::string(info.name) + " has compliance, not PID");
    const json& pid = j.at("pid");
    joint.pid = PidGains{r.number(pid, where + ".pid", "kp"), r.number(pid, where + ".pid", "ki"),
                         r.number_or(pid, where + ".pid", "kd", 0.0)};
    try {
      pid_to_raw(*joint.pid);
    } catch (const DynamixelError& error) {
      r.fail(where + ".pid", error.what());
    }
  }
  if (j.contains("compliance")) {
    if (info.has_pid)
      r.fail(where + ".compliance", std::string(info.name) + " has PID, not compliance");
    const json& c = j.at("compliance");
    joint.compliance_margin =
        static_cast<std::uint8_t>(r.integer(c, where + ".compliance", "margin", 0, 255));
    joint.compliance_slope =
        static_cast<std::uint8_t>(r.integer(c, where + ".compliance", "slope", 0, 254));
  }
  joint.torque_limit = r.number_or(j, where, "torque_limit", 1.0);
  if (!(joint.torque_limit >= 0 && joint.torque_limit <= 1)) {
    r.fail(where + ".torque_limit", "must be a fraction in 0..1");
  }
  const double rpm = r.number_or(j, where, "moving_speed_rpm", 0.0);
  joint.moving_speed = rpm * 2 * std::numbers::pi / 60.0;
  try {
    speed_to_raw(joint.model, joint.moving_speed);
  } catch (const DynamixelError& error) {
    r.fail(where + ".moving_speed_rpm", error.what());
  }
  return joint;
}

// The gripper joints must be joints of the arm, their angles within those joints' limits.
GripperConfig parse_gripper(const Reader& r, const json& g, const ArmConfig& config) {
  GripperConfig gripper;
  const json& list = r.field(g, "gripper", "joints");
  if (!list.is_array() || list.empty()) r.fail("gripper.joints", "expected a non-empty array");
  for (const json& name : list) {
    if (!name.is_string() || !config.joint_index(name.get<std::string>())) {
      r.fail("gripper.joints", "unknown joint " + name.dump());
    }
    gripper.joints.push_back(name.get<std::string>());
  }
  for (const char* key : {"open_deg", "closed_deg"}) {
    const json& values = r.field(g, "gripper", key);
    if (!values.is_array() || values.size() != gripper.joints.size()) {
      r.fail(std::string("gripper.") + key, "expected one angle per gripper joint");
    }
    auto& out = std::string(key) == "open_deg" ? gripper.open_position : gripper.closed_position;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!values[k].is_number()) r.fail(std::string("gripper.") + key, "expected numbers");
      const double q = values[k].get<double>() * kDegree;
      const JointConfig& joint = config.joints[*config.joint_index(gripper.joints[k])];
      if (q < joint.min_position - 1e-9 || q > joint.max_position + 1e-9) {
        r.fail(std::string("gripper.") + key, gripper.joints[k] + " angle outside its limits");
      }
      out.push_back(q);
    }
  }
  gripper.grasp_load = r.number_or(g, "gripper", "grasp_load", gripper.grasp_load);
  if (!(gripper.grasp_load > 0 && gripper.grasp_load <= 1))
    r.fail("gripper.grasp_load", "must be in (0, 1]");
  return gripper;
}

SimulationConfig parse_simulation(const Reader& r, const json& s, const ArmConfig& config) {
  SimulationConfig sim = config.simulation;
  if (s.contains("objects")) {
    for (const json& o : s.at("objects")) {
      SimulatedObject object{r.text(o, "simulation.objects", "joint"),
                             r.number(o, "simulation.objects", "blocked_at_deg") * kDegree};
      if (!config.joint_index(object.joint))
        r.fail("simulation.objects", "unknown joint " + object.joint);
      sim.objects.push_back(object);
    }
  }
  if (s.contains("initial_deg")) {
    for (const auto& [name, value] : s.at("initial_deg").items()) {
      if (!config.joint_index(name)) r.fail("simulation.initial_deg", "unknown joint " + name);
      if (!value.is_number()) r.fail("simulation.initial_deg." + name, "expected a number");
      sim.initial_positions.emplace_back(name, value.get<double>() * kDegree);
    }
  }
  sim.voltage = r.number_or(s, "simulation", "voltage", sim.voltage);
  sim.ambient_temperature = r.number_or(s, "simulation", "ambient_c", sim.ambient_temperature);
  sim.heating_per_second =
      r.number_or(s, "simulation", "heating_c_per_s", sim.heating_per_second);
  sim.cooling_time_constant =
      r.number_or(s, "simulation", "cooling_time_constant_s", sim.cooling_time_constant);
  if (s.contains("return_delay_time")) {
    sim.return_delay_time =
        static_cast<std::uint8_t>(r.integer(s, "simulation", "return_delay_time", 0, 254));
  }
  if (s.contains("check_baud")) {
    if (!s.at("check_baud").is_boolean())
      r.fail("simulation.check_baud", "expected true or false");
    sim.check_baud = s.at("check_baud").get<bool>();
  }
  sim.seed = static_cast<std::uint32_t>(r.integer_or(s, "simulation", "seed", 0, 4294967295L, 1));
  return sim;
}

}  // namespace

double joint_to_servo_radians(const JointConfig& joint, double q) {
  return ticks_to_radians(joint.model, joint.zero_ticks) + joint.direction * q;
}

double servo_to_joint_radians(const JointConfig& joint, double servo_radians) {
  return (servo_radians - ticks_to_radians(joint.model, joint.zero_ticks)) * joint.direction;
}

std::optional<std::size_t> ArmConfig::joint_index(const std::string& name) const {
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (joints[k].name == name || joints[k].urdf_joint == name) return k;
  }
  return std::nullopt;
}

ArmConfig parse_arm_config(const std::string& json_text, const std::string& origin) {
  const Reader r{origin};
  json root;
  try {
    root = support::parse_json_document(json_text, origin);
  } catch (const support::JsonDocumentError& error) {
    throw DynamixelError(ErrorKind::Config, error.what());
  }
  if (!root.is_object()) r.fail("top level", "expected an object");
  ArmConfig config;
  if (root.contains("port")) config.port = r.text(root, "top level", "port");
  config.baud = r.number_or(root, "top level", "baud", 1000000.0);
  if (!(config.baud > 0)) r.fail("baud", "must be positive");
  if (root.contains("bus")) {
    const json& bus = root.at("bus");
    config.bus.retries =
        static_cast<int>(r.integer_or(bus, "bus", "retries", 0, 10, config.bus.retries));
    config.bus.latency = std::chrono::microseconds(static_cast<long>(
        r.number_or(bus, "bus", "latency_ms", config.bus.latency.count() / 1000.0) * 1000.0));
    config.bus.status_return_level =
        static_cast<int>(r.integer_or(bus, "bus", "status_return_level", 0, 2, 2));
  }
  const json& joints = r.field(root, "top level", "joints");
  if (!joints.is_array() || joints.empty()) r.fail("joints", "expected a non-empty array");
  std::set<int> ids;
  std::set<std::string> names;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::string where = "joints[" + std::to_string(k) + "]";
    JointConfig joint = parse_joint(r, joints[k], where);
    if (!ids.insert(joint.id).second)
      r.fail(where + ".id", "ID " + std::to_string(joint.id) + " used twice");
    if (!names.insert(joint.name).second)
      r.fail(where + ".name", "'" + joint.name + "' used twice");
    config.joints.push_back(std::move(joint));
  }
  if (root.contains("gripper")) config.gripper = parse_gripper(r, root.at("gripper"), config);
  if (root.contains("simulation")) {
    config.simulation = parse_simulation(r, root.at("simulation"), config);
  }
  return config;
}

ArmConfig load_arm_config(const std::string& path) {
  try {
    return parse_arm_config(support::read_input_file(path), path);
  } catch (const support::InputFileError& error) {
    throw DynamixelError(ErrorKind::Config, std::string(error.what()) + " (arm configuration)");
  }
}

}  // namespace lookahead::robot::dynamixel
