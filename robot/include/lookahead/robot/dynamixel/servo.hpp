#pragma once
// Typed, range-checked access to one servo's control table in SI units. Every write is
// checked against the model's register range (and the conversion's representable range)
// before a byte is sent; registers the model lacks throw Unsupported.
//
//   Servo waist{bus, 1, Model::MX28};
//   waist.set_pid({4.0, 4.9, 0.0});
//   waist.set_goal_position(centre_radians(Model::MX28) + 0.5);
//   double q = waist.present_position();
//
// Exceptions: DynamixelError (OutOfRange, Unsupported, and the bus's kinds).

#include <cstdint>

#include "lookahead/robot/dynamixel/bus.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"

namespace lookahead::robot::dynamixel {

struct PresentState {
  double position = 0;  // rad, servo frame (0 at tick 0)
  double speed = 0;     // rad/s, positive = CCW
  double load = 0;      // fraction of max torque, positive = CCW
};

class Servo {
 public:
  Servo(Bus& bus, std::uint8_t id, Model model) : bus_(&bus), id_(id), model_(model) {}

  std::uint8_t id() const { return id_; }
  Model model() const { return model_; }

  std::uint16_t read_raw(Register reg);
  void write_raw(Register reg, std::uint16_t value);  // range-checked first

  double present_position();     // rad
  double present_speed();        // rad/s
  double present_load();         // fraction
  PresentState present_state();  // one READ of position, speed and load
  double present_voltage();      // V
  double present_temperature();  // degrees Celsius (the servo's unit)
  bool moving();

  void set_goal_position(double radians);
  double goal_position();
  void set_moving_speed(double rad_s);  // 0 = the servo's maximum, uncontrolled
  double moving_speed();
  void set_torque_limit(double fraction);
  double torque_limit();
  void set_torque_enabled(bool on);
  bool torque_enabled();

  // MX only (Unsupported on AX).
  void set_pid(const PidGains& gains);
  PidGains pid();
  // AX only: margin in ticks, slope raw (2..128 steps).
  void set_compliance(std::uint8_t margin, std::uint8_t slope);

  // EEPROM: angle limits in servo-frame radians.
  void set_angle_limits(double cw_radians, double ccw_radians);

 private:
  Bus* bus_;
  std::uint8_t id_;
  Model model_;
};

}  // namespace lookahead::robot::dynamixel
