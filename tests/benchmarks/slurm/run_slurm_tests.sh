#!/usr/bin/env bash
# ctest's `suite_slurm`: starts a one-node Slurm cluster (scripts/slurm-local-cluster.sh) in a
# temporary folder, runs the Slurm tests of the suite against it, and stops it whatever
# happens. Exit 77 (ctest: skipped) only when not root.
#   run_slurm_tests.sh TEST_BINARY [gtest options]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
binary="$1"
shift
if [ "$(id -u)" -ne 0 ]; then
  echo "suite_slurm: skipped: the one-node Slurm cluster needs root to start its daemons" >&2
  exit 77
fi
cluster="$(mktemp -d /tmp/lookahead-slurm-test.XXXXXX)"
export LOOKAHEAD_SLURM_DIR="$cluster"
export LOOKAHEAD_SLURM_PORT="${LOOKAHEAD_SLURM_PORT:-16917}"
trap '"$root/scripts/slurm-local-cluster.sh" stop "$cluster" || true' EXIT
"$root/scripts/slurm-local-cluster.sh" start "$cluster"
export SLURM_CONF="$cluster/slurm.conf"
"$binary" "$@"
