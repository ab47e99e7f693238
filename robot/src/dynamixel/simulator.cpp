#include "lookahead/robot/dynamixel/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "lookahead/robot/dynamixel/errors.hpp"

namespace lookahead::robot::dynamixel {

namespace {

constexpr std::uint8_t bit(ServoErrorBit b) {
  return static_cast<std::uint8_t>(b);
}
constexpr double kMaxStep = 0.005;  // s: physics integration step
constexpr auto kStalePartial = std::chrono::milliseconds(100);

struct SimServo {
  SimServoConfig config;
  const ModelInfo* info = nullptr;
  std::array<std::uint8_t, 256> memory{};
  double position = 0;  // ticks
  double velocity = 0;  // ticks/s, positive = CCW
  double load = 0;      // raw units, signed, positive = CCW
  double temperature = 30;
  bool stalled = false;
  double stall_time = 0;
  bool overload = false;
  std::uint8_t alarms = 0;
  bool locked = false;
  std::optional<std::pair<std::uint8_t, Bytes>> registered;
  FaultConfig fault;
  double tick_ms = 0;

  std::uint8_t id() const { return memory[3]; }
  Model model() const { return info->model; }

  std::uint16_t get(Register reg) const {
    const RegisterInfo* r = find_register(model(), reg);
    if (!r) return 0;
    return r->size == 1
               ? memory[r->address]
               : static_cast<std::uint16_t>(memory[r->address] | (memory[r->address + 1] << 8));
  }
  void set(Register reg, std::uint16_t value) {
    const RegisterInfo* r = find_register(model(), reg);
    if (!r) return;
    memory[r->address] = static_cast<std::uint8_t>(value & 0xFF);
    if (r->size == 2) memory[r->address + 1] = static_cast<std::uint8_t>(value >> 8);
  }
  bool wheel_mode() const {
    return get(Register::CwAngleLimit) == 0 && get(Register::CcwAngleLimit) == 0;
  }
  double ticks_per_second(double rpm) const {
    const double ticks_per_rev =
        (info->max_position + 1.0) * 2 * std::numbers::pi / info->position_range_rad;
    return rpm / 60.0 * ticks_per_rev;
  }
  double rpm_from_ticks_per_second(double v) const {
    const double ticks_per_rev =
        (info->max_position + 1.0) * 2 * std::numbers::pi / info->position_range_rad;
    return v / ticks_per_rev * 60.0;
  }
};

void power_on_defaults(SimServo& s, double ambient) {
  s.memory.fill(0);
  for (const RegisterInfo& r : control_table(s.model())) {
    if (r.initial) {
      s.memory[r.address] = static_cast<std::uint8_t>(*r.initial & 0xFF);
      if (r.size == 2) s.memory[r.address + 1] = static_cast<std::uint8_t>(*r.initial >> 8);
    }
  }
  s.set(Register::TorqueLimit, s.get(Register::MaxTorque));
  s.temperature = ambient;
}

std::uint16_t encode_signed(double magnitude_raw, bool negative) {
  const auto m = static_cast<std::uint16_t>(std::min(1023.0, std::round(std::abs(magnitude_raw))));
  return static_cast<std::uint16_t>(m | ((negative && m != 0) ? 0x400 : 0));
}

}  // namespace

SimulatorConfig SimulatorConfig::thesis_arm() {
  SimulatorConfig config;
  const Model models[] = {Model::MX28, Model::MX106, Model::MX106, Model::MX64,
                          Model::MX64, Model::AX18A, Model::AX18A};
  for (int k = 0; k < 7; ++k) {
    SimServoConfig servo;
    servo.id = static_cast<std::uint8_t>(k + 1);
    servo.model = models[k];
    servo.baud_register = 1;
    config.servos.push_back(servo);
  }
  return config;
}

namespace {
double sim_start_angle(const ArmConfig& arm, const JointConfig& joint) {
  for (const auto& [name, q] : arm.simulation.initial_positions) {
    if (name == joint.name || name == joint.urdf_joint) return q;
  }
  return 0.0;
}
}  // namespace

SimulatorConfig SimulatorConfig::from_arm(const ArmConfig& arm) {
  SimulatorConfig config;
  const SimulationConfig& sim = arm.simulation;
  config.voltage = sim.voltage;
  config.ambient_temperature = sim.ambient_temperature;
  config.heating_per_second = sim.heating_per_second;
  config.cooling_time_constant = sim.cooling_time_constant;
  config.check_baud = sim.check_baud;
  config.seed = sim.seed;
  for (const JointConfig& joint : arm.joints) {
    SimServoConfig servo;
    servo.id = joint.id;
    servo.model = joint.model;
    servo.baud_register = baud_register_for(joint.model, arm.baud);
    servo.return_delay_time = sim.return_delay_time;
    servo.initial_position = joint.zero_ticks;
    for (const auto& [name, q] : sim.initial_positions) {
      if (name == joint.name || name == joint.urdf_joint) {
        servo.initial_position = radians_to_ticks(joint.model, joint_to_servo_radians(joint, q));
      }
    }
    for (const SimulatedObject& object : sim.objects) {
      if (object.joint == joint.name || object.joint == joint.urdf_joint) {
        servo.blocked_at =
            radians_to_ticks(joint.model, joint_to_servo_radians(joint, object.blocked_at));
        // The object is met while closing a gripper finger, otherwise while moving toward it
        // from the start position.
        double towards = object.blocked_at - sim_start_angle(arm, joint);
        if (arm.gripper) {
          for (std::size_t k = 0; k < arm.gripper->joints.size(); ++k) {
            const auto index = arm.joint_index(arm.gripper->joints[k]);
            if (index && &arm.joints[*index] == &joint) {
              towards = arm.gripper->closed_position[k] - arm.gripper->open_position[k];
            }
          }
        }
        servo.blocked_direction = (towards * joint.direction) >= 0 ? 1 : -1;
      }
    }
    config.servos.push_back(servo);
  }
  return config;
}

struct SimulatedChain::Impl {
  SimulatorConfig config;
  std::vector<SimServo> servos;
  PacketParser parser;
  SimClock::time_point last_time;
  SimClock::time_point last_receive;
  std::mt19937 rng;
  std::uint64_t packets = 0;
  double voltage;

  Impl(SimulatorConfig c, SimClock::time_point now)
      : config(std::move(c)),
        last_time(now),
        last_receive(now),
        rng(config.seed),
        voltage(config.voltage) {
    for (const SimServoConfig& sc : config.servos) {
      if (sc.id > kMaxId) throw DynamixelError(ErrorKind::Config, "simulator: servo ID above 253");
      for (const SimServo& other : servos) {
        if (other.id() == sc.id) {
          throw DynamixelError(ErrorKind::Config,
                               "simulator: ID " + std::to_string(sc.id) + " used twice");
        }
      }
      SimServo s;
      s.config = sc;
      s.info = &model_info(sc.model);
      power_on_defaults(s, config.ambient_temperature);
      s.set(Register::Id, sc.id);
      s.set(Register::BaudRate, sc.baud_register);
      if (sc.return_delay_time) s.set(Register::ReturnDelayTime, *sc.return_delay_time);
      const std::uint16_t start =
          sc.initial_position.value_or(static_cast<std::uint16_t>((s.info->max_position + 1) / 2));
      s.position = std::min<double>(start, s.info->max_position);
      s.set(Register::GoalPosition, static_cast<std::uint16_t>(s.position));
      servos.push_back(std::move(s));
    }
    update_registers();
  }

  SimServo* find(std::uint8_t id) {
    for (SimServo& s : servos) {
      if (s.id() == id) return &s;
    }
    return nullptr;
  }

  bool hears(const SimServo& s, double line_baud) const {
    if (s.fault.dead) return false;
    if (!config.check_baud || line_baud <= 0) return true;
    const double rate =
        baud_from_register(s.model(), static_cast<std::uint8_t>(s.get(Register::BaudRate)));
    return std::abs(rate - line_baud) <= 0.03 * line_baud;
  }

  // --- physics -------------------------------------------------------------------------
  void step(SimServo& s, double dt) {
    const std::uint16_t torque_limit = s.get(Register::TorqueLimit);
    const bool torque_on = s.get(Register::TorqueEnable) != 0 && torque_limit > 0;
    const double max_rpm = s.info->no_load_speed_rpm;
    s.stalled = false;
    if (!torque_on) {
      s.velocity = 0;
      s.load = 0;
    } else if (s.wheel_mode()) {
      const std::uint16_t raw = s.get(Register::MovingSpeed);
      const double rpm = std::min((raw & 0x3FF) * s.info->speed_unit_rpm, max_rpm);
      const double v = s.ticks_per_second(rpm) * ((raw & 0x400) ? -1.0 : 1.0);
      const double span = s.info->max_position + 1.0;
      s.position = std::fmod(s.position + v * dt + span, span);
      s.velocity = v;
      s.load = v == 0 ? 0 : (v > 0 ? 1 : -1) * std::min(100.0, torque_limit / 2.0);
    } else {
      const std::uint16_t raw = s.get(Register::MovingSpeed) & 0x3FF;
      const double rpm = raw == 0 ? max_rpm : std::min(raw * s.info->speed_unit_rpm, max_rpm);
      const double v = s.ticks_per_second(rpm);
      const double goal = s.get(Register::GoalPosition);
      const double delta = goal - s.position;
      const double direction = delta > 0 ? 1.0 : -1.0;
      double next = std::abs(delta) <= v * dt ? goal : s.position + direction * v * dt;
      if (s.config.blocked_at && delta != 0 && direction == s.config.blocked_direction) {
        const double block = *s.config.blocked_at;
        const bool ahead = (block - s.position) * direction >= 0;
        if (ahead && (next - block) * direction >= 0) {
          next = block;
          s.stalled = (goal - block) * direction > 0;
        }
      }
      s.velocity = s.stalled ? 0.0 : (next - s.position) / dt;
      s.position = next;
      if (s.stalled) {
        s.load = direction * torque_limit;
      } else if (s.velocity != 0) {
        s.load = direction * std::min(100.0, torque_limit / 2.0);
      } else {
        s.load = 0;
      }
    }
    // Heat from load, Newtonian cooling toward ambient.
    s.temperature +=
        dt * (config.heating_per_second * std::abs(s.load) / 1023.0 -
              (s.temperature - config.ambient_temperature) / config.cooling_time_constant);
    const std::uint16_t max_torque = s.get(Register::MaxTorque);
    if (s.stalled && torque_limit >= max_torque) {
      s.stall_time += dt;
      if (s.stall_time >= config.overload_after) s.overload = true;
    } else {
      s.stall_time = 0;
    }
    std::uint8_t alarms = 0;
    const double decivolts = voltage * 10.0;
    if (decivolts < s.get(Register::MinVoltageLimit) ||
        decivolts > s.get(Register::MaxVoltageLimit)) {
      alarms |= bit(ServoErrorBit::InputVoltage);
    }
    if (s.temperature > s.get(Register::TemperatureLimit))
      alarms |= bit(ServoErrorBit::Overheating);
    if (s.overload) alarms |= bit(ServoErrorBit::Overload);
    s.alarms = alarms;
    if (alarms & s.get(Register::Shutdown)) s.set(Register::TorqueLimit, 0);
    s.tick_ms += dt * 1000.0;
  }

  void update_registers() {
    for (SimServo& s : servos) {
      s.set(Register::PresentPosition,
            static_cast<std::uint16_t>(
                std::clamp(std::round(s.position), 0.0, double(s.info->max_position))));
      const double rpm = s.rpm_from_ticks_per_second(std::abs(s.velocity));
      s.set(Register::PresentSpeed, encode_signed(rpm / s.info->speed_unit_rpm, s.velocity < 0));
      s.set(Register::PresentLoad, encode_signed(s.load, s.load < 0));
      s.set(Register::PresentVoltage,
            static_cast<std::uint16_t>(std::clamp(std::round(voltage * 10), 0.0, 255.0)));
      s.set(Register::PresentTemperature,
            static_cast<std::uint16_t>(std::clamp(std::round(s.temperature), 0.0, 255.0)));
      const bool at_goal = s.wheel_mode()
                               ? s.velocity == 0
                               : std::abs(s.position - s.get(Register::GoalPosition)) < 0.5;
      s.set(Register::Moving,
            (s.velocity != 0 || s.stalled ||
             (!at_goal && s.get(Register::TorqueEnable) && s.get(Register::TorqueLimit) > 0))
                ? 1
                : 0);
      s.set(Register::RealtimeTick,
            static_cast<std::uint16_t>(static_cast<long>(s.tick_ms) % 32768));
    }
  }

  void advance(SimClock::time_point now) {
    double dt = std::chrono::duration<double>(now - last_time).count();
    if (dt <= 0) return;
    last_time = now;
    while (dt > 0) {
      const double h = std::min(dt, kMaxStep);
      for (SimServo& s : servos) step(s, h);
      dt -= h;
    }
    update_registers();
  }

  // --- control table access ---------------------------------------------------------------
  // Validates a write (whole registers, writable, in range, goal inside the angle limits) and
  // returns the refusal bits; applies it only when there are none.
  std::uint8_t write(SimServo& s, std::uint8_t address, std::span<const std::uint8_t> data,
                     bool apply) {
    const std::size_t end = address + data.size();
    if (data.empty() || end > s.info->table_size) return bit(ServoErrorBit::Range);
    std::array<std::uint8_t, 256> next = s.memory;
    std::copy(data.begin(), data.end(), next.begin() + address);
    std::uint8_t errors = 0;
    for (std::size_t p = address; p < end;) {
      const RegisterInfo* r = nullptr;
      for (const RegisterInfo& info : control_table(s.model())) {
        if (p >= info.address && p < std::size_t(info.address) + info.size) r = &info;
      }
      if (!r) {  // reserved byte: ignored
        next[p] = s.memory[p];
        ++p;
        continue;
      }
      if (r->address < address || r->address + r->size > end) return bit(ServoErrorBit::Range);
      if (r->access == Access::ReadOnly) return bit(ServoErrorBit::Range);
      if (r->area == Area::Eeprom && s.locked) return bit(ServoErrorBit::Range);
      const std::uint16_t value =
          r->size == 1 ? next[r->address]
                       : static_cast<std::uint16_t>(next[r->address] | (next[r->address + 1] << 8));
      if (value < r->min || value > r->max) return bit(ServoErrorBit::Range);
      p = r->address + r->size;
    }
    // Mode-dependent checks on the resulting table.
    auto value_of = [&](Register reg) {
      const RegisterInfo& r = register_info(s.model(), reg);
      return r.size == 1 ? next[r.address]
                         : static_cast<std::uint16_t>(next[r.address] | (next[r.address + 1] << 8));
    };
    const bool wheel =
        value_of(Register::CwAngleLimit) == 0 && value_of(Register::CcwAngleLimit) == 0;
    const RegisterInfo& goal = register_info(s.model(), Register::GoalPosition);
    const RegisterInfo& speed = register_info(s.model(), Register::MovingSpeed);
    if (!wheel && speed.address >= address && speed.address < end &&
        value_of(Register::MovingSpeed) > 1023) {
      return bit(ServoErrorBit::Range);
    }
    if (!wheel && goal.address >= address && goal.address < end) {
      const std::uint16_t g = value_of(Register::GoalPosition);
      if (g < value_of(Register::CwAngleLimit) || g > value_of(Register::CcwAngleLimit)) {
        errors |= bit(ServoErrorBit::AngleLimit);
      }
    }
    if (errors || !apply) return errors;
    const bool torque_written = address <= 24 && end > 24;
    s.memory = next;
    if (torque_written) {
      s.overload = false;
      s.stall_time = 0;
    }
    if (s.get(Register::Lock)) s.locked = true;
    return 0;
  }

  std::uint8_t status_error(const SimServo& s, std::uint8_t refusal) const {
    return static_cast<std::uint8_t>(refusal | s.alarms);
  }

  void reply(std::vector<ScheduledReply>& out, SimServo& s, std::uint8_t error, const Bytes& params,
             SimClock::time_point earliest, bool& dropped) {
    dropped = false;
    const auto delay =
        std::chrono::microseconds(2 * s.get(Register::ReturnDelayTime)) + s.fault.delay;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    if (s.fault.drop_probability > 0 && uniform(rng) < s.fault.drop_probability) {
      dropped = true;
      return;
    }
    Bytes bytes = make_status(s.id(), error, params);
    if (s.fault.corrupt_probability > 0 && uniform(rng) < s.fault.corrupt_probability) {
      std::uniform_int_distribution<std::size_t> where(2, bytes.size() - 1);
      std::uniform_int_distribution<int> flip(1, 255);
      bytes[where(rng)] ^= static_cast<std::uint8_t>(flip(rng));
    }
    SimClock::time_point due = earliest + delay;
    if (!out.empty()) due = std::max(due, out.back().due);
    out.push_back(ScheduledReply{due, std::move(bytes)});
  }

  void handle(const Packet& packet, SimClock::time_point now, double line_baud,
              std::vector<ScheduledReply>& out) {
    ++packets;
    const auto inst = static_cast<Instruction>(packet.code);
    if (inst == Instruction::SyncWrite) return sync_write(packet, line_baud);
    if (inst == Instruction::BulkRead) return bulk_read(packet, now, line_baud, out);
    bool dropped = false;
    for (SimServo* s : addressed(packet, line_baud)) execute(*s, packet, now, out, dropped);
  }

  void sync_write(const Packet& packet, double line_baud) {
    if (packet.id != kBroadcastId || packet.params.size() < 2) return;
    const std::uint8_t address = packet.params[0];
    const std::size_t length = packet.params[1];
    if (length == 0 || (packet.params.size() - 2) % (length + 1) != 0) return;
    for (std::size_t k = 2; k + length < packet.params.size(); k += length + 1) {
      SimServo* s = find(packet.params[k]);
      if (!s || !hears(*s, line_baud)) continue;
      write(*s, address, std::span<const std::uint8_t>(packet.params).subspan(k + 1, length), true);
    }
  }

  void bulk_read(const Packet& packet, SimClock::time_point now, double line_baud,
                 std::vector<ScheduledReply>& out) {
    if (packet.id != kBroadcastId || packet.params.empty() || (packet.params.size() - 1) % 3 != 0) {
      return;
    }
    bool dropped = false;
    SimClock::time_point earliest = now;
    for (std::size_t k = 1; k + 2 < packet.params.size(); k += 3) {
      const std::uint8_t length = packet.params[k];
      SimServo* s = find(packet.params[k + 1]);
      const std::uint8_t address = packet.params[k + 2];
      // The chain stops where a servo does not answer: the next one waits for its status.
      if (!s || !hears(*s, line_baud) || !s->info->has_bulk_read) return;
      if (std::size_t(address) + length > s->info->table_size || length == 0) {
        reply(out, *s, status_error(*s, bit(ServoErrorBit::Range)), {}, earliest, dropped);
      } else {
        Bytes data(s->memory.begin() + address, s->memory.begin() + address + length);
        reply(out, *s, status_error(*s, 0), data, earliest, dropped);
      }
      if (dropped) return;
      earliest = out.back().due;
    }
  }

  // The servos a packet speaks to: all that hear the line for a broadcast, else every servo
  // with that ID (on a real bus two equal IDs collide).
  std::vector<SimServo*> addressed(const Packet& packet, double line_baud) {
    std::vector<SimServo*> targets;
    for (SimServo& s : servos) {
      if ((packet.id == kBroadcastId || s.id() == packet.id) && hears(s, line_baud)) {
        targets.push_back(&s);
      }
    }
    return targets;
  }

  // One servo carries out an instruction packet and answers as its status return level says.
  void execute(SimServo& s, const Packet& packet, SimClock::time_point now,
               std::vector<ScheduledReply>& out, bool& dropped) {
    const auto inst = static_cast<Instruction>(packet.code);
    const bool broadcast = packet.id == kBroadcastId;
    const int level = s.get(Register::StatusReturnLevel);
    std::uint8_t refusal = 0;
    Bytes data;
    bool answer = !broadcast && level >= 2;
    switch (inst) {
      case Instruction::Ping:
        answer = !broadcast;
        break;
      case Instruction::Read: {
        answer = !broadcast && level >= 1;
        if (packet.params.size() != 2) {
          refusal = bit(ServoErrorBit::Instruction);
        } else if (packet.params[1] == 0 ||
                   std::size_t(packet.params[0]) + packet.params[1] > s.info->table_size) {
          refusal = bit(ServoErrorBit::Range);
        } else {
          data.assign(s.memory.begin() + packet.params[0],
                      s.memory.begin() + packet.params[0] + packet.params[1]);
        }
        break;
      }
      case Instruction::Write:
        if (packet.params.size() < 2) {
          refusal = bit(ServoErrorBit::Instruction);
        } else {
          refusal = write(s, packet.params[0],
                          std::span<const std::uint8_t>(packet.params).subspan(1), true);
        }
        break;
      case Instruction::RegWrite:
        if (packet.params.size() < 2) {
          refusal = bit(ServoErrorBit::Instruction);
        } else {
          const auto bytes = std::span<const std::uint8_t>(packet.params).subspan(1);
          refusal = write(s, packet.params[0], bytes, false);
          if (!refusal) {
            s.registered = std::make_pair(packet.params[0], Bytes(bytes.begin(), bytes.end()));
            s.set(Register::Registered, 1);
          }
        }
        break;
      case Instruction::Action:
        if (!s.registered) {
          refusal = bit(ServoErrorBit::Instruction);
        } else {
          refusal = write(s, s.registered->first, s.registered->second, true);
          s.registered.reset();
          s.set(Register::Registered, 0);
        }
        break;
      case Instruction::Reset: {
        // Replies with the old ID, then returns to the factory defaults (ID 1, default baud).
        const std::uint8_t error = status_error(s, 0);
        if (answer) reply(out, s, error, {}, now, dropped);
        answer = false;
        power_on_defaults(s, s.temperature);
        s.set(Register::GoalPosition, static_cast<std::uint16_t>(std::round(s.position)));
        s.registered.reset();
        s.locked = false;
        break;
      }
      default:
        refusal = bit(ServoErrorBit::Instruction);
        break;
    }
    if (answer) reply(out, s, status_error(s, refusal), refusal ? Bytes{} : data, now, dropped);
  }
};

SimulatedChain::SimulatedChain(SimulatorConfig config, SimClock::time_point now)
    : impl_(std::make_unique<Impl>(std::move(config), now)) {}
SimulatedChain::~SimulatedChain() = default;
SimulatedChain::SimulatedChain(SimulatedChain&&) noexcept = default;
SimulatedChain& SimulatedChain::operator=(SimulatedChain&&) noexcept = default;

std::vector<ScheduledReply> SimulatedChain::receive(std::span<const std::uint8_t> bytes,
                                                    SimClock::time_point now, double line_baud) {
  impl_->advance(now);
  if (impl_->parser.buffered() > 0 && now - impl_->last_receive > kStalePartial)
    impl_->parser.clear();
  impl_->last_receive = now;
  impl_->parser.feed(bytes);
  std::vector<ScheduledReply> out;
  while (auto packet = impl_->parser.next()) impl_->handle(*packet, now, line_baud, out);
  impl_->update_registers();
  return out;
}

void SimulatedChain::advance(SimClock::time_point now) {
  impl_->advance(now);
}

void SimulatedChain::power_cycle(SimClock::time_point now) {
  impl_->advance(now);
  for (SimServo& s : impl_->servos) {
    const auto eeprom = s.memory;
    const double temperature = s.temperature;
    power_on_defaults(s, temperature);
    std::copy(eeprom.begin(), eeprom.begin() + 24, s.memory.begin());
    s.set(Register::TorqueLimit, s.get(Register::MaxTorque));
    s.set(Register::GoalPosition, static_cast<std::uint16_t>(std::round(s.position)));
    s.velocity = 0;
    s.load = 0;
    s.overload = false;
    s.stall_time = 0;
    s.locked = false;
    s.registered.reset();
  }
  impl_->update_registers();
}

void SimulatedChain::set_fault(std::uint8_t id, const FaultConfig& fault) {
  SimServo* s = impl_->find(id);
  if (!s)
    throw DynamixelError(ErrorKind::Config, "simulator: no servo with ID " + std::to_string(id),
                         id);
  s->fault = fault;
}

void SimulatedChain::clear_faults() {
  for (SimServo& s : impl_->servos) s.fault = FaultConfig{};
}

void SimulatedChain::set_object(std::uint8_t id, std::optional<std::uint16_t> ticks,
                                int direction) {
  SimServo* s = impl_->find(id);
  if (!s)
    throw DynamixelError(ErrorKind::Config, "simulator: no servo with ID " + std::to_string(id),
                         id);
  if (direction != 1 && direction != -1) {
    throw DynamixelError(ErrorKind::Config, "simulator: object direction must be +1 or -1", id);
  }
  s->config.blocked_at = ticks;
  s->config.blocked_direction = direction;
}

void SimulatedChain::set_voltage(double volts) {
  impl_->voltage = volts;
  impl_->advance(impl_->last_time + std::chrono::microseconds(1));
}

std::optional<SimServoState> SimulatedChain::state(std::uint8_t id) const {
  SimServo* s = impl_->find(id);
  if (!s) return std::nullopt;
  return SimServoState{s->id(),
                       s->model(),
                       s->position,
                       s->get(Register::GoalPosition),
                       s->get(Register::TorqueEnable) != 0,
                       s->temperature,
                       s->stalled,
                       s->alarms};
}

std::optional<std::uint16_t> SimulatedChain::register_value(std::uint8_t id, Register reg) const {
  SimServo* s = impl_->find(id);
  if (!s || !find_register(s->model(), reg)) return std::nullopt;
  return s->get(reg);
}

std::uint64_t SimulatedChain::packets_received() const {
  return impl_->packets;
}
std::uint64_t SimulatedChain::corrupt_packets() const {
  return impl_->parser.bad_frames();
}

}  // namespace lookahead::robot::dynamixel
