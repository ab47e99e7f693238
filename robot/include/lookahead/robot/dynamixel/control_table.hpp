#pragma once
// Control tables of the servos on the thesis arm (Protocol 1.0 firmware): MX-28, MX-64,
// MX-106 and AX-18A, from the ROBOTIS e-manual. Each register has an address, a size, an
// area (EEPROM survives power-off, RAM does not), an access (read-only or read/write), the
// range of raw values a write may carry, the factory default and its unit.
//
// Units at this edge are the servo's raw ones; the conversions below turn them into SI:
//   position  MX 0..4095 over 360 deg (centre 2048), AX 0..1023 over 300 deg (centre 512)
//   speed     about 0.114 rpm (MX) / 0.111 rpm (AX) per unit; present speed and load carry the
//             direction in bit 10 (0..1023 CCW, 1024..2047 CW)
//   load      0..1023 = 0..100 % of the maximum torque (about 0.1 % per unit), bit 10 direction
//   PID (MX)  Kp = P / 8, Ki = I * 1000 / 2048, Kd = D * 4 / 1000; AX has compliance instead
// Conversions that cannot represent a value throw DynamixelError(OutOfRange) so nothing out
// of range ever reaches the wire.
//
// Exceptions: DynamixelError (OutOfRange, Unsupported), as each function says.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace lookahead::robot::dynamixel {

enum class Model { MX28, MX64, MX106, AX18A };

std::string_view to_string(Model model);                        // "MX-28", ...
std::optional<Model> model_from_string(std::string_view name);  // accepts "MX-28", "mx28", ...
std::optional<Model> model_from_number(std::uint16_t model_number);

struct ModelInfo {
  Model model;
  std::string_view name;
  std::uint16_t model_number;     // register 0
  std::uint8_t firmware_version;  // what the simulator reports
  std::uint16_t max_position;     // 4095 or 1023
  double position_range_rad;      // 2 pi (MX) or 300 deg (AX) over max_position + 1 ticks
  double speed_unit_rpm;          // 0.114 or 0.111
  double no_load_speed_rpm;       // at 12 V
  double stall_torque_nm;         // at 12 V
  bool has_pid;                   // MX: PID gains; AX: compliance margin/slope
  bool has_bulk_read;             // MX only
  std::uint8_t table_size;        // bytes of control table memory
};
const ModelInfo& model_info(Model model);

enum class Register {
  ModelNumber,
  FirmwareVersion,
  Id,
  BaudRate,
  ReturnDelayTime,
  CwAngleLimit,
  CcwAngleLimit,
  DriveMode,
  TemperatureLimit,
  MinVoltageLimit,
  MaxVoltageLimit,
  MaxTorque,
  StatusReturnLevel,
  AlarmLed,
  Shutdown,
  MultiTurnOffset,
  ResolutionDivider,
  TorqueEnable,
  Led,
  DGain,
  IGain,
  PGain,
  CwComplianceMargin,
  CcwComplianceMargin,
  CwComplianceSlope,
  CcwComplianceSlope,
  GoalPosition,
  MovingSpeed,
  TorqueLimit,
  PresentPosition,
  PresentSpeed,
  PresentLoad,
  PresentVoltage,
  PresentTemperature,
  Registered,
  Moving,
  Lock,
  Punch,
  RealtimeTick,
  Current,
  TorqueControlModeEnable,
  GoalTorque,
  GoalAcceleration,
};

enum class Area { Eeprom, Ram };
enum class Access { ReadOnly, ReadWrite };

struct RegisterInfo {
  Register reg;
  std::string_view name;  // e.g. "goal_position"
  std::uint8_t address;
  std::uint8_t size;  // 1 or 2 bytes, little endian
  Area area;
  Access access;
  std::uint16_t min;  // raw range accepted by a write
  std::uint16_t max;
  std::optional<std::uint16_t> initial;  // factory default; none = set at power-on by the servo
  std::string_view unit;
};

// All registers of a model, sorted by address.
std::span<const RegisterInfo> control_table(Model model);
// The register, or nullptr if the model does not have it.
const RegisterInfo* find_register(Model model, Register reg);
const RegisterInfo* find_register(Model model, std::string_view name);
// Like find_register but throws DynamixelError(Unsupported).
const RegisterInfo& register_info(Model model, Register reg);
// The register starting exactly at `address`, or nullptr.
const RegisterInfo* register_at(Model model, std::uint8_t address);

// Throws DynamixelError(OutOfRange) naming the register when raw is outside [min, max].
void check_raw_range(Model model, const RegisterInfo& info, long raw);

// Baud rate register value <-> bits per second: 2 000 000 / (value + 1), and 250..252 on MX
// for 2.25, 2.5 and 3 Mbps.
double baud_from_register(Model model, std::uint8_t value);
// The register value whose rate is within 3 % of bps, else OutOfRange.
std::uint8_t baud_register_for(Model model, double bps);

// Positions: servo-frame angle in radians, 0 at tick 0 (the centre tick is half the range).
double ticks_to_radians(Model model, std::uint16_t ticks);
std::uint16_t radians_to_ticks(Model model, double radians);  // rounds; OutOfRange if outside
double centre_radians(Model model);

// Moving speed (joint mode): rad/s -> raw 1..1023 (0 means "as fast as possible" on the
// servo and is produced only for speed_rad_s == 0). OutOfRange when negative or too fast.
std::uint16_t speed_to_raw(Model model, double speed_rad_s);
double raw_to_speed(Model model, std::uint16_t raw);  // moving speed register, unsigned
// Present speed: signed rad/s, positive = CCW.
double present_speed_to_radians(Model model, std::uint16_t raw);
// Present load: signed fraction of the maximum torque in [-1, 1], positive = CCW.
double present_load_to_fraction(std::uint16_t raw);
// Torque limit / max torque: fraction 0..1 <-> 0..1023.
std::uint16_t torque_fraction_to_raw(double fraction);
double raw_to_torque_fraction(std::uint16_t raw);
double voltage_from_raw(std::uint8_t raw);  // volts

struct PidGains {
  double kp = 0;
  double ki = 0;
  double kd = 0;
};
struct PidRaw {
  std::uint8_t p = 0;
  std::uint8_t i = 0;
  std::uint8_t d = 0;
};
// Nearest representable raw gains; OutOfRange when a gain is negative or above 254 raw.
PidRaw pid_to_raw(const PidGains& gains);
PidGains raw_to_pid(const PidRaw& raw);

}  // namespace lookahead::robot::dynamixel
