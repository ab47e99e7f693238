#!/usr/bin/env bash
# Configures and builds build-sanitize/: every library, program and test suite with clang-14
# and address+undefined sanitizers, plus the libFuzzer targets of tests/fuzz/ in the same tree
# (one sanitized build serves the tests and the fuzzers). Extra arguments are build targets
# (default: all). Warnings as errors are the Release build's job (scripts/build.sh, gcc).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LOOKAHEAD_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${LOOKAHEAD_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DLOOKAHEAD_SANITIZE=ON -DLOOKAHEAD_BUILD_FUZZERS=ON -DLOOKAHEAD_WERROR=OFF \
  -DLOOKAHEAD_BUILD_BENCHMARKS=OFF ${LOOKAHEAD_SANITIZE_CMAKE_ARGS:-} >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$build" -j "$jobs" --target "$@"
else
  cmake --build "$build" -j "$jobs"
fi
