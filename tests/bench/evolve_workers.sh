#!/usr/bin/env bash
# Evaluations per second of `adam evolve` with 1 and 2 worker processes (and more if
# asked), on the same config in one go, with the peak memory of each run.
#   tests/bench/evolve_workers.sh [CONFIG] [WORKERS...]     (default: examples/demo.toml 1 2)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
config=${1:-$top/examples/demo.toml}
shift || true
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(1 2)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-8s %14s %12s %14s\n' workers evals/s wall_s peak_MB
base=""
for n in "${counts[@]}"; do
  /usr/bin/time -f '%M' -o "$work/mem$n" "$adam" evolve "$config" --out "$work/run$n" --workers "$n" --quiet >/dev/null
  rate=$(grep -o '"evaluations_per_second": [0-9.]*' "$work/run$n/run.json" | grep -o '[0-9.]*$')
  wall=$(grep -o '"wall_seconds": [0-9.]*' "$work/run$n/run.json" | grep -o '[0-9.]*$')
  mem=$(awk '{printf "%.1f", $1/1024}' "$work/mem$n")
  printf '%-8s %14.1f %12.1f %14s\n' "$n" "$rate" "$wall" "$mem"
  [ -n "$base" ] || base=$rate
done
echo "ratio to the first: $(awk -v a="$base" -v b="$rate" 'BEGIN{printf "%.2f", b/a}') (last row / first row)"
