#pragma once
// A Linux serial port (or pseudo-terminal) as a Transport: 8N1, raw mode, no flow control,
// any baud rate including 1 Mbps through termios2/BOTHER, reads with poll() deadlines.
//
// Exceptions: DynamixelError(Io) with the OS reason.

#include <string>

#include "lookahead/robot/dynamixel/transport.hpp"

namespace lookahead::robot::dynamixel {

class SerialPort final : public Transport {
 public:
  // Opens and configures `path`; throws DynamixelError(Io) with the OS reason.
  SerialPort(const std::string& path, double baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> buffer, std::chrono::microseconds timeout) override;
  void flush_input() override;
  double baud() const override { return baud_; }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double baud_;
  int fd_ = -1;
};

}  // namespace lookahead::robot::dynamixel
