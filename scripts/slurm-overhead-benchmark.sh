#!/usr/bin/env bash
# The Slurm back end's own cost: a suite of RUNS runs that do nothing (`exit 11`, an
# "unsolvable" verdict without a plan to validate) over benchmarks/ipc, run locally and
# through Slurm, so that what remains is the suite's submit, track and merge work and
# Slurm's per-task start-up.
#   SLURM_CONF=... scripts/slurm-overhead-benchmark.sh [RUNS_PER_TASK...]   (default 1 10)
# Prints, per configuration: wall time, the submitting process's CPU time (with the sbatch
# and squeue it ran), the submit and merge wall times, and their sums per run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
suite="${LOOKAHEAD_SUITE:-$root/build/bin/suite}"
[ -n "${SLURM_CONF:-}" ] || { echo "set SLURM_CONF (scripts/slurm-local-cluster.sh start)" >&2; exit 2; }
work="$(mktemp -d /tmp/lookahead-slurm-overhead.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cat >"$work/nop.suite" <<EOF
domains $root/benchmarks/ipc
time-limit 20
memory-limit 1024
config nop = command exit 11
EOF
runs="$("$suite" list --suite "$work/nop.suite" | wc -l)"
echo "runs: $runs (benchmarks/ipc x one configuration that exits at once)"

seconds() { date +%s.%N; }
measure() {  # label, then the command; prints wall and CPU seconds
  local label="$1" start end
  shift
  start="$(seconds)"
  /usr/bin/time -f "%U %S" -o "$work/time" "$@" >/dev/null 2>"$work/$label.err"
  end="$(seconds)"
  read -r user sys <"$work/time"
  echo "$label $(echo "$end - $start" | bc) $(echo "$user + $sys" | bc)"
}

read -r _ local_wall local_cpu < <(measure local "$suite" run --suite "$work/nop.suite" \
  --out "$work/local" --jobs 2 --no-progress)
echo "local --jobs 2: wall ${local_wall} s, suite CPU ${local_cpu} s"

for k in "${@:-1 10}"; do
  for per in $k; do
    read -r _ wall cpu < <(measure "slurm-$per" "$suite" run --suite "$work/nop.suite" \
      --out "$work/slurm-$per" --backend slurm --runs-per-task "$per" --no-progress)
    tasks="$(grep -o '[0-9]* array tasks' "$work/slurm-$per.err" | head -n1)"
    # The same submission again with --no-wait, then collect: the submit and merge phases.
    read -r _ submit_wall submit_cpu < <(measure "submit-$per" "$suite" run --suite \
      "$work/nop.suite" --out "$work/split-$per" --backend slurm --runs-per-task "$per" --no-wait)
    job="$(cat "$work/split-$per/slurm/submission-1.job")"
    while [ -n "$(squeue --noheader --jobs="$job" 2>/dev/null)" ]; do sleep 1; done
    read -r _ merge_wall merge_cpu < <(measure "collect-$per" "$suite" collect "$work/split-$per")
    echo "slurm, $per runs per task ($tasks): wall ${wall} s, suite CPU ${cpu} s" \
      "($(echo "scale=2; 1000 * $cpu / $runs" | bc) ms per run);" \
      "submit ${submit_wall} s, merge ${merge_wall} s" \
      "($(echo "scale=2; 1000 * ($submit_wall + $merge_wall) / $runs" | bc) ms per run);" \
      "wall over local: $(echo "scale=1; 1000 * ($wall - $local_wall) / $runs" | bc) ms per run"
    lines="$(wc -l <"$work/slurm-$per/results.jsonl")"
    [ "$lines" -eq "$runs" ] || echo "  MISMATCH: $lines results for $runs runs"
  done
done
