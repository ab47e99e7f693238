// libFuzzer entry point for instruction packets in the simulator: the fuzzer's bytes arrive on
// the thesis arm's simulated bus in chunks, with time advancing between them. The simulator
// may answer, refuse or ignore them; it must not crash or report a servo outside its table.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/simulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace dxl = lookahead::robot::dynamixel;
  using namespace std::chrono_literals;
  auto now = dxl::SimClock::time_point{} + 1000s;
  dxl::SimulatedChain chain(dxl::SimulatorConfig::thesis_arm(), now);
  std::size_t at = 0;
  while (at < size) {
    const std::size_t chunk = std::min<std::size_t>(size - at, 1 + data[at] % 24);
    chain.receive(std::span<const std::uint8_t>(data + at, chunk), now, 1e6);
    at += chunk;
    now += 3ms;
    chain.advance(now);
  }
  for (std::uint8_t id = 0; id <= dxl::kMaxId; ++id) {
    if (auto state = chain.state(id)) {
      const double max = dxl::model_info(state->model).max_position;
      if (!(state->position_ticks >= 0 && state->position_ticks <= max)) {
        std::fprintf(stderr, "fuzz_dxl_instruction: servo %d at %d ticks\n", int(id),
                     static_cast<int>(state->position_ticks));
        std::abort();
      }
    }
  }
  return 0;
}
