#!/usr/bin/env bash
# Fuzzes every parser of outside input with libFuzzer for a bounded time each: builds the
# targets of tests/fuzz/ in the sanitizer build (scripts/build-sanitize.sh: clang, address +
# undefined sanitizers, coverage on our libraries) and runs each for N seconds (first
# argument, default 20) from its committed seed corpus (tests/fuzz/corpus/<target>/ plus the
# project's own files of that kind). Fails on any crash, leak, timeout, out-of-memory input or
# broken property. Targets run side by side, one per core (LOOKAHEAD_JOBS). A second argument
# limits the run to the targets named in it ("grammar plan").
set -euo pipefail
seconds="${1:-20}"
only="${2:-}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LOOKAHEAD_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
corpus_root="$root/tests/fuzz/corpus"

targets=(grammar plan urdf json_files frame dxl_status dxl_instruction)
if [ -n "$only" ]; then read -r -a targets <<<"$only"; fi

LOOKAHEAD_SANITIZE_BUILD_DIR="$build" "$root/scripts/build-sanitize.sh" "${targets[@]/#/fuzz_}"

# seed_dirs TARGET: the committed seeds, and for the PDDL parser the project's domains and
# the smallest files of each IPC domain (copied, as libFuzzer reads whole directories).
seed_dirs() {
  local target="$1" seeds="$build/fuzz-seeds/$1" n=0
  rm -rf "$seeds"
  mkdir -p "$seeds"
  [ -d "$corpus_root/$target" ] && cp "$corpus_root/$target"/* "$seeds"/
  case "$target" in
    grammar)
      while IFS= read -r -d '' file; do
        n=$((n + 1)); cp "$file" "$seeds/pddl-$n.pddl"
      done < <(find "$root/pddl" -name '*.pddl' -size -16k -print0 | sort -z)
      for dir in "$root"/benchmarks/ipc/*/; do
        while IFS= read -r file; do
          n=$((n + 1)); cp "$file" "$seeds/ipc-$n.pddl"
        done < <(find "$dir" -name '*.pddl' -size -16k | sort | head -n 3)
      done ;;
    urdf) cp "$root"/robot/urdf/*.urdf "$seeds"/ ;;
    json_files) cp "$root"/robot/config/*.json "$root"/tests/robot/perception/data/*.json "$seeds"/ ;;
  esac
  echo "$seeds"
}

max_len() {
  case "$1" in
    grammar | urdf) echo 16384 ;;
    plan | json_files) echo 8192 ;;
    frame) echo 4096 ;;
    *) echo 512 ;;
  esac
}

# fuzz_one TARGET: N seconds of libFuzzer on TARGET; non-zero on a crash, a leak, a timeout
# (-timeout seconds for one input) or an out-of-memory input.
fuzz_one() {
  local target="$1" seeds corpus artifacts dict=()
  seeds="$(seed_dirs "$target")"
  corpus="$build/fuzz-corpus/$target"
  artifacts="$build/fuzz-artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  [ "$target" = grammar ] && dict=(-dict="$root/tests/fuzz/pddl.dict")
  echo "fuzz_$target: $(ls "$seeds" | wc -l) seed files, ${seconds}s"
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" \
    "$build/bin/fuzz_$target" -max_total_time="$seconds" -max_len="$(max_len "$target")" \
    -timeout=10 -rss_limit_mb=2048 "${dict[@]}" -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" "$seeds" 2>"$build/fuzz-$target.log" ||
    { tail -n 60 "$build/fuzz-$target.log"; echo "fuzz_$target: FAILED (artifacts in $artifacts)"; return 1; }
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$build/fuzz-$target.log" | tail -n 2 || true
  echo "fuzz_$target: no crash, leak or timeout in ${seconds}s"
}

# libFuzzer runs one process on one core: the targets run side by side, one per core, and
# each one's report is printed, in target order, when all have finished.
jobs="${LOOKAHEAD_JOBS:-$(nproc)}"
failed=0 running=0
for target in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
  fuzz_one "$target" >"$build/fuzz-$target.summary" 2>&1 &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
for target in "${targets[@]}"; do cat "$build/fuzz-$target.summary"; done
exit "$failed"
