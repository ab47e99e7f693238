// libFuzzer entry point for status packets on the driver side: the fuzzer's bytes are what the
// line delivers after each instruction, read by the Bus (framing, checksum, ID and length
// checks, retries, draining). Every transaction ends in data or a DynamixelError, in bounded
// time.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lookahead/robot/dynamixel/bus.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/protocol.hpp"

namespace {

namespace dxl = lookahead::robot::dynamixel;

// Hands out the fuzz input in chunks of its first byte's size, then stays silent.
class ScriptedLine final : public dxl::Transport {
 public:
  ScriptedLine(const std::uint8_t* data, std::size_t size) : bytes_(data, data + size) {
    chunk_ = bytes_.empty() ? 1 : 1 + bytes_[0] % 32;
  }
  void write(std::span<const std::uint8_t>) override {}
  std::size_t read(std::span<std::uint8_t> buffer, std::chrono::microseconds) override {
    const std::size_t n = std::min({buffer.size(), chunk_, bytes_.size() - at_});
    std::copy_n(bytes_.begin() + static_cast<std::ptrdiff_t>(at_), n, buffer.begin());
    at_ += n;
    return n;
  }
  void flush_input() override {}
  double baud() const override { return 1e6; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t chunk_ = 1;
  std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    dxl::PacketParser parser;
    parser.feed(std::span<const std::uint8_t>(data, size));
    while (parser.next()) {
    }
  }
  ScriptedLine line(data, size);
  dxl::Bus bus(line, {.retries = 1, .latency = std::chrono::microseconds(50),
                      .drain_quiet = std::chrono::microseconds(10)});
  try {
    bus.ping(1);
    bus.read(1, 36, 2);
    const std::vector<dxl::BulkReadEntry> reads = {{1, 0, 2}, {2, 36, 4}};
    bus.bulk_read(reads);
  } catch (const dxl::DynamixelError&) {
  }
  return 0;
}
