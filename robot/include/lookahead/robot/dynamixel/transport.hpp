#pragma once
// The byte pipe under the protocol: a serial port to a USB2Dynamixel, a pseudo-terminal to the
// simulator, or anything a test wants. Half-duplex request/response timing is the Bus's job;
// a Transport only moves bytes and waits with a deadline.
//
// Exceptions: implementations throw DynamixelError(Io).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>

namespace lookahead::robot::dynamixel {

class Transport {
 public:
  virtual ~Transport() = default;
  // Writes every byte (blocking) or throws DynamixelError(Io).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // Reads what is available, waiting at most `timeout` for the first byte. Returns the number
  // of bytes read, 0 on timeout. Throws DynamixelError(Io) on an OS error or a hang-up.
  virtual std::size_t read(std::span<std::uint8_t> buffer, std::chrono::microseconds timeout) = 0;
  // Discards bytes received but not yet read.
  virtual void flush_input() = 0;
  // The line rate in bits per second, used to compute timeouts from packet lengths.
  virtual double baud() const = 0;
};

}  // namespace lookahead::robot::dynamixel
