#include "lookahead/robot/dynamixel/bus.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "lookahead/robot/dynamixel/errors.hpp"

namespace lookahead::robot::dynamixel {

namespace {

using std::chrono::microseconds;
using Clock = std::chrono::steady_clock;

void check_id(std::uint8_t id, bool broadcast_allowed) {
  if (id <= kMaxId) return;
  if (id == kBroadcastId && broadcast_allowed) return;
  throw DynamixelError(ErrorKind::OutOfRange,
                       "servo ID " + std::to_string(id) +
                           (id == kBroadcastId ? " (broadcast) gets no reply for this instruction"
                                               : " outside 0..253"),
                       id);
}

std::string servo_name(std::uint8_t id) {
  return "servo " + std::to_string(id);
}

std::string milliseconds(microseconds t) {
  return std::to_string(t.count() / 1000) + "." + std::to_string((t.count() % 1000) / 100) + " ms";
}

}  // namespace

Bus::Bus(Transport& transport, BusOptions options) : transport_(transport), options_(options) {}

microseconds Bus::reply_timeout(std::size_t request_bytes, std::size_t reply_bytes) const {
  // 10 bits per byte on an 8N1 line, both directions, plus the fixed allowance.
  const double seconds =
      static_cast<double>(request_bytes + reply_bytes) * 10.0 / transport_.baud();
  return options_.latency + microseconds(static_cast<long>(std::ceil(seconds * 1e6)));
}

void Bus::record(const Packet& status) {
  last_errors_[status.id] = status.code;
}

void Bus::drain() {
  // Let a late or partial reply finish arriving, then throw it away, so that it cannot be
  // mistaken for the answer to the next attempt.
  std::uint8_t scratch[256];
  const auto give_up = Clock::now() + std::max(microseconds(100000), options_.drain_quiet * 10);
  while (Clock::now() < give_up) {
    if (transport_.read(scratch, options_.drain_quiet) == 0) break;
  }
  transport_.flush_input();
  parser_.clear();
}

Bus::Outcome Bus::receive(std::uint8_t id, std::size_t reply_params, microseconds timeout,
                          Packet& packet) {
  const auto deadline = Clock::now() + timeout;
  const std::size_t bad_before = parser_.bad_frames();
  bool unexpected = false;
  std::uint8_t buffer[256];
  for (;;) {
    while (auto next = parser_.next()) {
      if (next->id == id && next->params.size() == reply_params) {
        packet = std::move(*next);
        return Outcome::Ok;
      }
      // A refusal carries no parameters even for a READ: accept it so the caller sees why.
      if (next->id == id && next->params.empty() && (next->code & kRefusalBits)) {
        packet = std::move(*next);
        return Outcome::Ok;
      }
      unexpected = true;
    }
    const auto left = std::chrono::duration_cast<microseconds>(deadline - Clock::now());
    if (left.count() <= 0) break;
    const std::size_t n = transport_.read(buffer, left);
    if (n > 0) parser_.feed(std::span<const std::uint8_t>(buffer, n));
  }
  if (unexpected || parser_.bad_frames() != bad_before || parser_.buffered() > 0) {
    return Outcome::Corrupt;
  }
  return Outcome::Timeout;
}

std::optional<Packet> Bus::transact(const Bytes& request, std::uint8_t id, bool expect_reply,
                                    std::size_t reply_params) {
  ++statistics_.transactions;
  const microseconds timeout = reply_timeout(request.size(), reply_params + 6);
  Outcome last = Outcome::Timeout;
  const int attempts = 1 + std::max(0, options_.retries);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (attempt > 0) ++statistics_.retries;
    parser_.clear();
    transport_.flush_input();
    transport_.write(request);
    if (!expect_reply) return std::nullopt;
    Packet status;
    last = receive(id, reply_params, timeout, status);
    if (last == Outcome::Ok) {
      record(status);
      if (status.code & kRefusalBits) {
        throw DynamixelError(
            ErrorKind::ServoRefused,
            servo_name(id) + " refused the instruction: " + describe_errors(status.code), id,
            status.code);
      }
      return status;
    }
    if (last == Outcome::Timeout) ++statistics_.timeouts;
    if (last == Outcome::Corrupt) ++statistics_.corrupt_replies;
    drain();
  }
  if (last == Outcome::Corrupt) {
    throw DynamixelError(ErrorKind::CorruptReply,
                         servo_name(id) +
                             ": no valid status packet (bad checksum, length or ID) in " +
                             std::to_string(attempts) + " attempts",
                         id);
  }
  throw DynamixelError(ErrorKind::Timeout,
                       servo_name(id) + ": no status packet within " + milliseconds(timeout) +
                           " in " + std::to_string(attempts) + " attempts",
                       id);
}

bool Bus::ping(std::uint8_t id) {
  check_id(id, false);
  try {
    transact(make_ping(id), id, true, 0);
    return true;
  } catch (const DynamixelError& error) {
    if (error.kind() == ErrorKind::Timeout) return false;
    throw;
  }
}

Bytes Bus::read(std::uint8_t id, std::uint8_t address, std::uint8_t length) {
  check_id(id, false);
  if (length == 0) throw DynamixelError(ErrorKind::OutOfRange, "READ of 0 bytes", id);
  if (options_.status_return_level < 1) {
    throw DynamixelError(ErrorKind::Unsupported,
                         "READ needs status return level 1 or 2 (configured: 0)", id);
  }
  auto status = transact(make_read(id, address, length), id, true, length);
  return std::move(status->params);
}

void Bus::write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data) {
  check_id(id, true);
  transact(make_write(id, address, data), id,
           id != kBroadcastId && options_.status_return_level >= 2, 0);
}

void Bus::change_id(std::uint8_t id, std::uint8_t new_id) {
  check_id(id, false);
  check_id(new_id, false);
  if (new_id == id) return;
  if (ping(new_id)) {
    throw DynamixelError(ErrorKind::OutOfRange,
                         "ID " + std::to_string(new_id) + " already answers on the bus; " +
                             servo_name(id) + " keeps its ID",
                         id);
  }
  constexpr std::uint8_t kIdAddress = 3;  // the same on every Protocol 1.0 model
  const std::uint8_t data[] = {new_id};
  try {
    transact(make_write(id, kIdAddress, data), new_id, options_.status_return_level >= 2, 0);
  } catch (const DynamixelError& error) {
    // The write may have landed with its reply lost (a retry then went to the old ID).
    if (error.kind() != ErrorKind::Timeout && error.kind() != ErrorKind::CorruptReply) throw;
  }
  if (!ping(new_id)) {
    throw DynamixelError(ErrorKind::Timeout,
                         servo_name(id) + " did not answer under its new ID " +
                             std::to_string(new_id),
                         id);
  }
}

void Bus::reg_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data) {
  check_id(id, true);
  transact(make_reg_write(id, address, data), id,
           id != kBroadcastId && options_.status_return_level >= 2, 0);
}

void Bus::action(std::uint8_t id) {
  check_id(id, true);
  transact(make_action(id), id, id != kBroadcastId && options_.status_return_level >= 2, 0);
}

void Bus::reset(std::uint8_t id) {
  check_id(id, true);
  transact(make_reset(id), id, id != kBroadcastId && options_.status_return_level >= 2, 0);
}

void Bus::sync_write(std::uint8_t address, std::uint8_t length,
                     std::span<const SyncWriteEntry> entries) {
  for (const SyncWriteEntry& entry : entries) check_id(entry.id, false);
  if (entries.empty()) return;
  transact(make_sync_write(address, length, entries), kBroadcastId, false, 0);
}

std::vector<BulkReadResult> Bus::bulk_read(std::span<const BulkReadEntry> entries) {
  for (const BulkReadEntry& entry : entries) check_id(entry.id, false);
  std::vector<BulkReadResult> results;
  if (entries.empty()) return results;
  ++statistics_.transactions;
  const Bytes request = make_bulk_read(entries);
  const int attempts = 1 + std::max(0, options_.retries);
  Outcome last = Outcome::Timeout;
  std::uint8_t failed_id = entries.front().id;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (attempt > 0) ++statistics_.retries;
    results.clear();
    parser_.clear();
    transport_.flush_input();
    transport_.write(request);
    last = Outcome::Ok;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const BulkReadEntry& entry = entries[k];
      Packet status;
      const std::size_t request_bytes = k == 0 ? request.size() : 0;
      last =
          receive(entry.id, entry.length, reply_timeout(request_bytes, entry.length + 6u), status);
      if (last != Outcome::Ok) {
        // Blame the servo that failed on the first attempt: later attempts can fail earlier in
        // the chain because of the first one's late replies.
        if (attempt == 0) failed_id = entry.id;
        break;
      }
      record(status);
      if (status.code & kRefusalBits) {
        throw DynamixelError(
            ErrorKind::ServoRefused,
            servo_name(entry.id) + " refused BULK_READ: " + describe_errors(status.code), entry.id,
            status.code);
      }
      results.push_back(BulkReadResult{entry.id, std::move(status.params), status.code});
    }
    if (last == Outcome::Ok) return results;
    if (last == Outcome::Timeout) ++statistics_.timeouts;
    if (last == Outcome::Corrupt) ++statistics_.corrupt_replies;
    drain();
  }
  throw DynamixelError(
      last == Outcome::Corrupt ? ErrorKind::CorruptReply : ErrorKind::Timeout,
      "BULK_READ: " + servo_name(failed_id) +
          (last == Outcome::Corrupt ? " sent no valid status packet" : " did not answer") + " in " +
          std::to_string(attempts) + " attempts",
      failed_id);
}

}  // namespace lookahead::robot::dynamixel
