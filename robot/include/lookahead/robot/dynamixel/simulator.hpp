#pragma once
// A chain of simulated Protocol 1.0 servos, answering instruction bytes with status bytes
// exactly as the e-manual describes the real ones:
//   - each servo holds its model's control table memory with the factory defaults (EEPROM
//     values the thesis set, ID and baud, come from the configuration), read-only registers,
//     range and angle-limit errors, REG_WRITE/ACTION, RESET to factory defaults, the status
//     return level and return delay time, broadcast (no status), SYNC_WRITE and (MX) BULK_READ;
//   - a corrupt instruction packet (bad checksum) gets no reply at all;
//   - physics: in joint mode a servo with torque on moves toward its goal at its moving speed
//     (0 = the model's no-load speed); present position/speed/load follow; a finger closing on a
//     simulated object stalls there and reports load at its torque limit; temperature rises with
//     load and cools toward ambient; above the temperature limit the overheating bit is set and
//     (Shutdown register, default) the torque limit drops to 0; stalling at max torque for a
//     second raises overload;
//   - fault injection per servo: dropped replies, corrupted bytes, delayed replies, a dead
//     servo; random choices use a seeded std::mt19937.
// SimulatedChain is transport-free (feed bytes, collect timed replies) for unit tests;
// PtySimulator (pty_simulator.hpp) serves it on a pseudo-terminal.
//
// Exceptions: DynamixelError(Config) for an invalid configuration or an unknown servo ID; bad
//  packets are answered or dropped as a servo would, never thrown.

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/protocol.hpp"

namespace lookahead::robot::dynamixel {

using SimClock = std::chrono::steady_clock;

struct SimServoConfig {
  std::uint8_t id = 1;
  Model model = Model::MX28;
  std::uint8_t baud_register = 1;  // 1 = 1 Mbps
  std::optional<std::uint8_t> return_delay_time;
  std::optional<std::uint16_t> initial_position;  // ticks; default centre
  // An object the servo runs into at `blocked_at` ticks while moving in `blocked_direction`
  // (+1 increasing ticks = CCW, -1 decreasing = CW); motion away from it is free.
  std::optional<std::uint16_t> blocked_at;
  int blocked_direction = -1;
};

struct SimulatorConfig {
  std::vector<SimServoConfig> servos;
  double voltage = 12.0;
  double ambient_temperature = 30.0;
  double heating_per_second = 1.5;       // degrees C per second at full load
  double cooling_time_constant = 120.0;  // s
  double overload_after = 1.0;           // s stalled at max torque before the overload alarm
  bool check_baud = true;                // servos ignore a line at another baud rate
  std::uint32_t seed = 1;

  // The thesis arm: IDs 1-7 = MX-28, MX-106, MX-106, MX-64, MX-64, AX-18A, AX-18A at 1 Mbps.
  static SimulatorConfig thesis_arm();
  // From an arm configuration file: its joints, and its "simulation" section.
  static SimulatorConfig from_arm(const ArmConfig& arm);
};

struct FaultConfig {
  double drop_probability = 0;         // a reply is not sent
  double corrupt_probability = 0;      // one byte of a reply is flipped
  std::chrono::microseconds delay{0};  // added before each reply
  bool dead = false;                   // hears nothing, answers nothing
};

struct ScheduledReply {
  SimClock::time_point due;
  Bytes bytes;
};

// Snapshot of one servo for tests and tools.
struct SimServoState {
  std::uint8_t id;
  Model model;
  double position_ticks;
  std::uint16_t goal;
  bool torque_enabled;
  double temperature;
  bool stalled;
  std::uint8_t errors;  // current alarm bits
};

class SimulatedChain {
 public:
  explicit SimulatedChain(SimulatorConfig config, SimClock::time_point now = SimClock::now());
  ~SimulatedChain();
  SimulatedChain(SimulatedChain&&) noexcept;
  SimulatedChain& operator=(SimulatedChain&&) noexcept;

  // Bytes from the bus master at `line_baud` (the rate the line is set to; 0 = matches all).
  // Returns the status packets to send, with the time each is due.
  std::vector<ScheduledReply> receive(std::span<const std::uint8_t> bytes, SimClock::time_point now,
                                      double line_baud = 0);
  // Advances the physics to `now`.
  void advance(SimClock::time_point now);

  // Switches the power off and on: RAM returns to its initial values, EEPROM (addresses
  // below 24: ID, baud, limits, ...) keeps what was written, the EEPROM lock is released.
  void power_cycle(SimClock::time_point now);

  void set_fault(std::uint8_t id, const FaultConfig& fault);
  void clear_faults();
  // Places (or with nullopt removes) an object that stops servo `id` at `ticks` while it moves
  // in `direction` (+1 increasing ticks, -1 decreasing).
  void set_object(std::uint8_t id, std::optional<std::uint16_t> ticks, int direction = -1);
  void set_voltage(double volts);

  std::optional<SimServoState> state(std::uint8_t id) const;
  // Raw control table byte (for tests), nullopt if no such servo.
  std::optional<std::uint16_t> register_value(std::uint8_t id, Register reg) const;

  std::uint64_t packets_received() const;
  std::uint64_t corrupt_packets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookahead::robot::dynamixel
