#pragma once
// Errors of the Dynamixel driver: one exception type carrying a machine-readable kind, the
// servo it concerns (if any) and the servo's status error bits (if any), so that callers (the
// executor, tests) can branch on the cause instead of parsing a message.
//
// Exceptions: DynamixelError (with its ErrorKind) is what every Dynamixel function throws.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace lookahead::robot::dynamixel {

enum class ErrorKind {
  Timeout,       // no (complete) status packet before the deadline, after all retries
  CorruptReply,  // bytes arrived but no valid status packet (checksum, length, wrong id)
  ServoRefused,  // the servo answered with a refusal bit (range, angle limit, instruction,
                 // checksum)
  ServoAlarm,    // the servo reports a hardware alarm (input voltage, overheating, overload)
  OutOfRange,    // refused before sending: value outside the register's range or joint limits
  Unsupported,   // the model has no such register or instruction
  Io,            // the operating system refused a transport operation
  Config,        // a configuration file or value is invalid
  Stopped,       // the arm is emergency-stopped; initialise() again before commanding
};

std::string_view to_string(ErrorKind kind);

class DynamixelError : public std::runtime_error {
 public:
  DynamixelError(ErrorKind kind, std::string message, std::optional<std::uint8_t> id = {},
                 std::uint8_t servo_errors = 0);

  ErrorKind kind() const { return kind_; }
  // The servo the error concerns, when there is one.
  std::optional<std::uint8_t> id() const { return id_; }
  // Status packet error bits (see protocol.hpp ServoErrorBit), 0 when not from a status packet.
  std::uint8_t servo_errors() const { return servo_errors_; }

 private:
  ErrorKind kind_;
  std::optional<std::uint8_t> id_;
  std::uint8_t servo_errors_;
};

}  // namespace lookahead::robot::dynamixel
