#!/usr/bin/env bash
# Install what is missing, build (Release, warnings as errors) and run every test suite with
# ctest; then build every library and test suite again with address+undefined sanitizers and
# run all the tests (LOOKAHEAD_SANITIZED=1 lets benchmark-scale loops shrink, never checks);
# then fuzz every parser of outside input for a bounded time each (LOOKAHEAD_FUZZ_SECONDS,
# default 20 per target), in a clang build of the fuzzers.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
"$root/scripts/install-deps.sh"

echo "== release build and tests"
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

echo "== address+undefined sanitizer build of every library and test suite, all tests"
"$root/scripts/build-sanitize.sh"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LOOKAHEAD_SANITIZED=1 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure -j "$jobs"

if [ -x "$root/scripts/fuzz.sh" ]; then
  echo "== fuzzing every parser of outside input"
  "$root/scripts/fuzz.sh" "${LOOKAHEAD_FUZZ_SECONDS:-20}"
fi
echo "== all tests passed"
