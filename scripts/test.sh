#!/usr/bin/env bash
# Install what is missing, build (Release, gcc, warnings as errors) and run every test suite
# with ctest; then build every library, test suite and fuzzer again with clang and the address
# and undefined sanitizers and run all the tests there (LOOKAHEAD_SANITIZED=1 lets
# benchmark-scale loops shrink, never checks); then fuzz every parser of outside input for a
# bounded time each (LOOKAHEAD_FUZZ_SECONDS, default 20 per target) in that same build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
stage() { echo "== $1 (at $((SECONDS / 60)) min $((SECONDS % 60)) s)"; }
"$root/scripts/install-deps.sh"

stage "release build and tests"
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

stage "address+undefined sanitizer build (clang) of every library, test suite and fuzzer"
"$root/scripts/build-sanitize.sh"
stage "all tests under the sanitizers"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LOOKAHEAD_SANITIZED=1 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure -j "$jobs"

stage "fuzzing every parser of outside input"
"$root/scripts/fuzz.sh" "${LOOKAHEAD_FUZZ_SECONDS:-20}"
stage "all tests passed"
