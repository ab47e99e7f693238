#!/usr/bin/env bash
# Checks that the search expands exactly the states it expanded when the baseline was recorded:
# runs build/bin/search_equivalence on benchmarks/ipc (all 506 problems, every configuration,
# deterministic expansion budgets) and compares its output with baseline.tsv by compare.awk
# (equal fields, except the evaluation counts and EHC plans that the search redesign lowered on
# purpose). baseline.tsv was recorded from the search code before the redesign (commit 6c3606f).
#   benchmarks/search_equivalence/check.sh [BUILD_DIR [DOMAIN ...]]  compare (exit 1 on a
#       difference); with DOMAIN folders, only their problems are run and compared
#   RECORD=1 benchmarks/search_equivalence/check.sh [BUILD_DIR]      write a new baseline
# The whole run takes hours on a 2-core machine, nearly all of it A* with LM-cut on satellite's
# largest problems (p32 and p33: over an hour each, for the LM-cut evaluations of the few
# thousand states its budget generates); baseline.tsv holds every run but those two, which are
# then reported as not in the baseline. A check of one change can run a few domains in
# parallel processes.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
domains=("${@:2}")
if [[ "${RECORD:-0}" == 1 && ${#domains[@]} -gt 0 ]]; then
  echo "check.sh: RECORD=1 writes the whole baseline; give no DOMAIN" >&2
  exit 2
fi
out="$(mktemp)"
baseline="$(mktemp)"
trap 'rm -f "$out" "$baseline"' EXIT
nice -n 19 "$build/bin/search_equivalence" "$root/benchmarks/ipc" "${domains[@]}" > "$out"
if [[ "${RECORD:-0}" == 1 ]]; then
  cp "$out" "$here/baseline.tsv"
  echo "recorded $(wc -l < "$out") runs in $here/baseline.tsv"
  exit 0
fi
if [[ ${#domains[@]} -gt 0 ]]; then
  awk -F '\t' -v list="${domains[*]}" '
    BEGIN { n = split(list, d, " "); for (i = 1; i <= n; ++i) want[d[i]] = 1 }
    { split($1, p, "/"); if (p[1] in want) print }' "$here/baseline.tsv" > "$baseline"
else
  cp "$here/baseline.tsv" "$baseline"
fi
if ! awk -f "$here/compare.awk" "$baseline" "$out"; then
  echo "search behaviour differs from baseline.tsv (lines above: < baseline, > now)"
  exit 1
fi
