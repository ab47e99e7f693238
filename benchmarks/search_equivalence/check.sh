#!/usr/bin/env bash
# Checks that the search expands exactly the states it expanded when the baseline was recorded:
# runs build/bin/search_equivalence on benchmarks/ipc (all 506 problems, every configuration,
# deterministic expansion budgets) and compares its output with baseline.tsv by compare.awk
# (equal fields, except the evaluation counts and EHC plans that the search redesign lowered on
# purpose). baseline.tsv was recorded from the search code before the redesign (commit 6c3606f).
#   benchmarks/search_equivalence/check.sh [BUILD_DIR]        compare (exit 1 on a difference)
#   RECORD=1 benchmarks/search_equivalence/check.sh [BUILD_DIR] write a new baseline
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
nice -n 19 "$build/bin/search_equivalence" "$root/benchmarks/ipc" > "$out"
if [[ "${RECORD:-0}" == 1 ]]; then
  cp "$out" "$here/baseline.tsv"
  echo "recorded $(wc -l < "$out") runs in $here/baseline.tsv"
  exit 0
fi
if ! awk -f "$here/compare.awk" "$here/baseline.tsv" "$out"; then
  echo "search behaviour differs from baseline.tsv (lines above: < baseline, > now)"
  exit 1
fi
