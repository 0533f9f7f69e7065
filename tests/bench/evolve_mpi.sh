#!/usr/bin/env bash
# Evaluations per second of `adam evolve` on MPI ranks (1, 2 and 3 by default; rank 0
# evolves, the others evaluate) and, in the same go, with 1 and 2 worker processes.
# Ranks above the core count oversubscribe the machine.
#   tests/bench/evolve_mpi.sh [CONFIG] [RANKS...]     (default: examples/demo.toml 1 2 3)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
config=${1:-$top/examples/demo.toml}
shift || true
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(1 2 3)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate() { grep -o '"evaluations_per_second": [0-9.]*' "$1/run.json" | grep -o '[0-9.]*$'; }
printf '%-22s %10s %10s\n' how evaluators evals/s
for n in "${ranks[@]}"; do
  mpirun --oversubscribe -np "$n" "$adam" evolve "$config" --out "$work/mpi$n" --quiet --no-report >/dev/null
  printf '%-22s %10s %10.1f\n' "mpirun -np $n" "$([ "$n" -gt 1 ] && echo $((n - 1)) || echo 1)" "$(rate "$work/mpi$n")"
done
for w in 1 2; do
  "$adam" evolve "$config" --out "$work/pool$w" --workers "$w" --quiet --no-report >/dev/null
  printf '%-22s %10s %10.1f\n' "--workers $w" "$w" "$(rate "$work/pool$w")"
done
