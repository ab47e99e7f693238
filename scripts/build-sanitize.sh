#!/usr/bin/env bash
# Configures and builds build-sanitize/: every library, program and test suite with address and
# undefined-behaviour sanitizers, and the libFuzzer targets of tests/fuzz/, in one clang build
# (the libraries carry libFuzzer's coverage instrumentation, which the test programs ignore).
# Extra arguments are build targets (default: all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LOOKAHEAD_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${LOOKAHEAD_JOBS:-$(nproc)}"
# A build directory configured with another compiler (an older gcc sanitizer build) starts over:
# cmake cannot switch compilers in place.
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang++-14' "$build/CMakeCache.txt"; then
  rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"
fi
# A unity build (each target's sources compiled a few at a time as one file) takes a third less
# time here: the instrumented -O3 compile of the same Eigen, OpenCV and gtest code is shared. The
# release build (build.sh) keeps one file per unit, so a missing include still fails there.
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_UNITY_BUILD=ON -DLOOKAHEAD_SANITIZE=ON -DLOOKAHEAD_BUILD_FUZZERS=ON \
  -DLOOKAHEAD_WERROR=OFF -DLOOKAHEAD_BUILD_BENCHMARKS=OFF -DLOOKAHEAD_BUILD_PYTHON=OFF \
  ${LOOKAHEAD_SANITIZE_CMAKE_ARGS:-} >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$build" -j "$jobs" --target "$@"
else
  cmake --build "$build" -j "$jobs"
fi
