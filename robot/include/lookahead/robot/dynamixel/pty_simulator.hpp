#pragma once
// The simulator on a pseudo-terminal: owns an openpty() pair in raw mode and a thread that
// serves a SimulatedChain on the master side. Open slave_path() with SerialPort (or anything
// that speaks a serial line) exactly as a USB2Dynamixel port.
//
//   PtySimulator sim{SimulatorConfig::thesis_arm()};
//   SerialPort port{sim.slave_path(), 1e6};
//   sim.with_chain([](SimulatedChain& chain) { chain.set_fault(3, {.dead = true}); });
//
// The destructor stops the thread and closes the pty.
//
// Exceptions: the constructor throws DynamixelError(Io) when the pseudo-terminal or its wake-up
//  event cannot be made.

#include <functional>
#include <memory>
#include <string>

#include "lookahead/robot/dynamixel/simulator.hpp"

namespace lookahead::robot::dynamixel {

class PtySimulator {
 public:
  explicit PtySimulator(SimulatorConfig config);
  ~PtySimulator();
  PtySimulator(const PtySimulator&) = delete;
  PtySimulator& operator=(const PtySimulator&) = delete;

  const std::string& slave_path() const;
  // Runs `f` on the chain under the serving thread's lock (fault injection, inspection).
  void with_chain(const std::function<void(SimulatedChain&)>& f);
  // Stops serving (idempotent).
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookahead::robot::dynamixel
