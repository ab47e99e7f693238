#!/bin/sh
# The thesis' planning experiments (Section 5.1.3) with our planner, through `suite`:
#   Tables 5.1 and 5.2: the simple and the hard boxes-doors problems, every configuration;
#   Fig. 5.5: the n-box family (pddl/boxes-doors/generate.py), n = 1 .. MAX_N under a
#   5-minute limit, each configuration stopped at its first failure (stop-after-failure).
# Then `suite report` for both, and tables.py writes thesis-tables.md beside the thesis'
# figures, with the plots copied here.
#
# usage: benchmarks/thesis/run.sh [WORK_DIR]
# environment: SUITE (default build/bin/suite), PLANNER (default: beside suite), MAX_N (40),
#   TIME_LIMIT (300), MEMORY_LIMIT (8192, MB), JOBS (1), CONFIGS (the list below), PYTHON,
#   PARTS ("tables family"; "tables" alone reruns Tables 5.1 and 5.2 in minutes and keeps the
#   committed Fig. 5.5 results, whose run takes hours).
# Interrupted? Rerun the same command: `suite run` resumes where it stopped.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${1:-$root/build/thesis}
suite=${SUITE:-$root/build/bin/suite}
planner=${PLANNER:-$(dirname "$suite")/planner}
max_n=${MAX_N:-40}
time_limit=${TIME_LIMIT:-300}
memory_limit=${MEMORY_LIMIT:-8192}
jobs=${JOBS:-1}
python=${PYTHON:-python3}
parts=${PARTS:-tables family}
# The thesis' seven (BFS; A* and GBF with hmax, hadd, FF), then ours beyond them: A* with
# LM-cut (admissible) and the planner's default (lama-first with type-based exploration).
configs=${CONFIGS:-bfs-blind astar-hmax astar-hadd astar-ff gbf-hmax gbf-hadd gbf-ff astar-lmcut default}
domain_dir=$root/pddl/boxes-doors

mkdir -p "$work/boxes-doors-family"
cp "$domain_dir/domain.pddl" "$work/boxes-doors-family/domain.pddl"
# The family's problems: the committed ones (p01 .. p20), generated beyond.
n=1
while [ "$n" -le "$max_n" ]; do
  name=$(printf 'p%02d.pddl' "$n")
  if [ -f "$domain_dir/$name" ]; then
    cp "$domain_dir/$name" "$work/boxes-doors-family/$name"
  elif [ ! -f "$work/boxes-doors-family/$name" ]; then
    "$python" "$domain_dir/generate.py" "$n" "$work/boxes-doors-family" >/dev/null
  fi
  n=$((n + 1))
done

{
  echo "# Thesis Tables 5.1 and 5.2: the simple and the hard boxes-doors problems."
  echo "time-limit $time_limit"
  echo "memory-limit $memory_limit"
  echo "problem $domain_dir simple.pddl"
  echo "problem $domain_dir hard.pddl"
  for c in $configs; do echo "config $c"; done
} > "$work/tables.suite"
{
  echo "# Thesis Fig. 5.5: n boxes, n = 1 .. $max_n, each configuration until it fails."
  echo "time-limit $time_limit"
  echo "memory-limit $memory_limit"
  echo "stop-after-failure"
  echo "domains $work/boxes-doors-family"
  for c in $configs; do echo "config $c"; done
} > "$work/family.suite"

echo "planner: $planner ($(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown))"
case " $parts " in
  *" tables "*) ;;
  *) echo "PARTS must include tables" >&2; exit 2 ;;
esac
"$suite" run --suite "$work/tables.suite" --out "$work/tables" --planner "$planner" --jobs "$jobs"
"$suite" report "$work/tables" --title "Thesis Tables 5.1 and 5.2 (boxes-doors)" >/dev/null
family_options=""
case " $parts " in
  *" family "*)
    "$suite" run --suite "$work/family.suite" --out "$work/family" --planner "$planner" --jobs "$jobs"
    # The x axis is n, the number of boxes, which each problem name carries (p08: 8).
    "$suite" report "$work/family" --title "Thesis Fig. 5.5: the n-box family" --size name >/dev/null
    ;;
  *)
    # The committed Fig. 5.5 results stand in for a run.
    mkdir -p "$work/family-committed"
    cp "$here/results/family.csv" "$work/family-committed/results.csv"
    cp "$here/results/family.jsonl" "$work/family-committed/results.jsonl"
    rm -rf "$work/family" && mv "$work/family-committed" "$work/family"
    family_options="--family-kept"
    ;;
esac

"$python" "$here/tables.py" --tables "$work/tables" --family "$work/family" --out "$here" $family_options
echo "wrote $here/thesis-tables.md and the plots beside it"
