#pragma once
// Protocol 1.0 transactions over a Transport: one instruction packet out, at most one status
// packet back (none for the broadcast ID), with
//   - a reply deadline computed from the packet lengths and the baud rate plus a fixed
//     allowance for the adapter's latency and the servo's return delay,
//   - bounded retries on a timeout or a corrupt reply, draining and flushing the line after
//     every failed attempt so a late reply cannot be taken for the next one,
//   - refusals (range, angle limit, instruction, checksum bits) thrown as ServoRefused,
//   - alarms (voltage, overheating, overload) recorded per servo and reported through
//     alarms(); callers such as the Arm decide whether an alarm is fatal.
// Nothing here knows register meanings; see servo.hpp for typed access.
//
// Exceptions: DynamixelError (Timeout, ServoRefused, Corrupt, Io), as above.

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lookahead/robot/dynamixel/protocol.hpp"
#include "lookahead/robot/dynamixel/transport.hpp"

namespace lookahead::robot::dynamixel {

struct BusOptions {
  // Extra attempts after the first one on a timeout or corrupt reply.
  int retries = 2;
  // Fixed part of every reply deadline: adapter latency (an FTDI latency timer is 1..16 ms)
  // plus the servo's return delay (at most 508 us).
  std::chrono::microseconds latency{20000};
  // Quiet time that ends the drain after a failed attempt.
  std::chrono::microseconds drain_quiet{2000};
  // Status return level configured on the servos (0 none but PING, 1 READ only, 2 all).
  int status_return_level = 2;
};

struct BusStatistics {
  std::uint64_t transactions = 0;
  std::uint64_t retries = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t corrupt_replies = 0;
};

struct BulkReadResult {
  std::uint8_t id;
  Bytes data;
  std::uint8_t errors;
};

class Bus {
 public:
  explicit Bus(Transport& transport, BusOptions options = {});

  // True if the servo answered. Only a timeout counts as "absent"; other errors throw.
  bool ping(std::uint8_t id);
  // Reads `length` bytes from `address`.
  Bytes read(std::uint8_t id, std::uint8_t address, std::uint8_t length);
  // Writes data at address; with the broadcast ID nothing is awaited.
  void write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
  // Gives servo `id` the ID `new_id` (control table address 3). The servo answers the write
  // under its NEW ID, so that is the status packet awaited; a lost reply is settled by pinging
  // the new ID. Refused (OutOfRange, nothing sent) when `new_id` already answers: two servos
  // with one ID collide on the bus and can no longer be told apart.
  void change_id(std::uint8_t id, std::uint8_t new_id);
  void reg_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
  void action(std::uint8_t id = kBroadcastId);
  void reset(std::uint8_t id);
  // No status packets: the caller reads back what matters.
  void sync_write(std::uint8_t address, std::uint8_t length,
                  std::span<const SyncWriteEntry> entries);
  // MX only. Replies arrive in request order; a missing one ends the chain and throws.
  std::vector<BulkReadResult> bulk_read(std::span<const BulkReadEntry> entries);

  // Alarm bits from the servo's most recent status packet.
  std::uint8_t alarms(std::uint8_t id) const { return last_errors_[id] & kAlarmBits; }
  std::uint8_t last_errors(std::uint8_t id) const { return last_errors_[id]; }

  const BusOptions& options() const { return options_; }
  void set_options(const BusOptions& options) { options_ = options; }
  const BusStatistics& statistics() const { return statistics_; }
  Transport& transport() { return transport_; }

  // Deadline for a reply of `reply_bytes` after sending `request_bytes`.
  std::chrono::microseconds reply_timeout(std::size_t request_bytes, std::size_t reply_bytes) const;

 private:
  // One instruction with retries; returns the status packet (nullopt when none is expected).
  std::optional<Packet> transact(const Bytes& request, std::uint8_t id, bool expect_reply,
                                 std::size_t reply_params);
  enum class Outcome { Ok, Timeout, Corrupt };
  Outcome receive(std::uint8_t id, std::size_t reply_params, std::chrono::microseconds timeout,
                  Packet& packet);
  void drain();
  void record(const Packet& status);

  Transport& transport_;
  BusOptions options_;
  BusStatistics statistics_;
  PacketParser parser_;
  std::array<std::uint8_t, 256> last_errors_{};
};

}  // namespace lookahead::robot::dynamixel
