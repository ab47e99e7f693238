#!/usr/bin/env bash
# Configures and builds build-sanitize/: every library, program and test suite with address and
# undefined-behaviour sanitizers, with the same compiler as the Release build (gcc), so the
# tests see the same code generation as there. Extra arguments are build targets (default:
# all). The libFuzzer targets need clang and have their own build (scripts/fuzz.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LOOKAHEAD_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${LOOKAHEAD_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLOOKAHEAD_SANITIZE=ON \
  -DLOOKAHEAD_BUILD_FUZZERS=OFF -DLOOKAHEAD_WERROR=OFF -DLOOKAHEAD_BUILD_BENCHMARKS=OFF \
  ${LOOKAHEAD_SANITIZE_CMAKE_ARGS:-} >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$build" -j "$jobs" --target "$@"
else
  cmake --build "$build" -j "$jobs"
fi
