#pragma once
// Dynamixel Protocol 1.0 packets, byte-exact with the ROBOTIS e-manual.
//
//   instruction  FF FF ID LEN INST PARAM... CHK     LEN = number of params + 2
//   status       FF FF ID LEN ERR  PARAM... CHK     CHK = ~(ID + LEN + INST/ERR + params) & 0xFF
//
// make_* build instruction packets (and make_status the simulator's replies); PacketParser
// takes bytes in any chunking and yields whole packets, resynchronising on the FF FF header
// after noise, a bad length or a bad checksum. Both directions share the frame, so the same
// parser serves the driver (status packets) and the simulator (instruction packets).
// The error byte of a status packet decodes into named ServoErrorBit flags.
//
// Exceptions: building a packet throws std::invalid_argument when it cannot be encoded (too
//  many parameters, mismatched SYNC_WRITE entries); parsing reports errors in its result.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lookahead::robot::dynamixel {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxId = 0xFD;  // 0..253 are servo IDs

enum class Instruction : std::uint8_t {
  Ping = 0x01,
  Read = 0x02,
  Write = 0x03,
  RegWrite = 0x04,
  Action = 0x05,
  Reset = 0x06,
  SyncWrite = 0x83,
  BulkRead = 0x92,  // MX series only
};

// Bits of a status packet's error byte.
enum class ServoErrorBit : std::uint8_t {
  InputVoltage = 0x01,
  AngleLimit = 0x02,
  Overheating = 0x04,
  Range = 0x08,
  Checksum = 0x10,
  Overload = 0x20,
  Instruction = 0x40,
};

// Bits that mean the instruction was refused (nothing happened), versus alarms that report
// the servo's condition while the instruction was carried out.
inline constexpr std::uint8_t kRefusalBits = 0x02 | 0x08 | 0x10 | 0x40;
inline constexpr std::uint8_t kAlarmBits = 0x01 | 0x04 | 0x20;

inline bool has(std::uint8_t bits, ServoErrorBit bit) {
  return (bits & static_cast<std::uint8_t>(bit)) != 0;
}
std::string_view to_string(ServoErrorBit bit);
// "overload, overheating" style list of the set bits ("none" when 0).
std::string describe_errors(std::uint8_t bits);
std::vector<ServoErrorBit> error_bits(std::uint8_t bits);

// Checksum over ID, LEN, INST/ERR and params (the bytes between the header and CHK).
std::uint8_t checksum(std::span<const std::uint8_t> body);

Bytes make_packet(std::uint8_t id, std::uint8_t code, std::span<const std::uint8_t> params);
Bytes make_ping(std::uint8_t id);
Bytes make_read(std::uint8_t id, std::uint8_t address, std::uint8_t length);
Bytes make_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
Bytes make_reg_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
Bytes make_action(std::uint8_t id = kBroadcastId);
Bytes make_reset(std::uint8_t id);

struct SyncWriteEntry {
  std::uint8_t id;
  Bytes data;  // exactly `length` bytes
};
// SYNC_WRITE to the broadcast ID; LEN = (L + 1) * N + 4.
Bytes make_sync_write(std::uint8_t address, std::uint8_t length,
                      std::span<const SyncWriteEntry> entries);

struct BulkReadEntry {
  std::uint8_t id;
  std::uint8_t address;
  std::uint8_t length;
};
// BULK_READ to the broadcast ID: params 00 then (L, ID, ADDR) per servo; LEN = 3N + 3.
Bytes make_bulk_read(std::span<const BulkReadEntry> entries);

Bytes make_status(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params);

// A framed packet of either direction: `code` is the instruction or the error byte.
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t code = 0;
  Bytes params;
  bool operator==(const Packet&) const = default;
};

// Incremental framing. feed() appends bytes; next() returns the next valid packet, or nothing
// when more bytes are needed. Invalid frames are skipped one byte at a time so that a valid
// packet following noise is still found.
class PacketParser {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<Packet> next();
  void clear();

  std::size_t buffered() const { return buffer_.size() - start_; }
  // Counters since construction: bytes skipped while resynchronising, frames whose checksum
  // or length did not match.
  std::size_t discarded_bytes() const { return discarded_; }
  std::size_t bad_frames() const { return bad_frames_; }

 private:
  void drop(std::size_t count);
  Bytes buffer_;
  std::size_t start_ = 0;
  std::size_t discarded_ = 0;
  std::size_t bad_frames_ = 0;
};

}  // namespace lookahead::robot::dynamixel
