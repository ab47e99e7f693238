#pragma once
// Elapsed wall time on the monotonic clock, the one every phase timer and limit here uses.
//
// Exceptions: none.

#include <chrono>

namespace lookahead::support {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace lookahead::support
