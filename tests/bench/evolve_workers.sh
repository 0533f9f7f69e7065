#!/usr/bin/env bash
# Evaluations per second of `adam evolve` with 1 and 2 worker processes (and more if
# asked), on the same config in one go, with the peak memory of each run: the evolution
# itself, then the report that `adam evolve` would write at its end (its movie and stills).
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
megabytes() { awk '{printf "%.1f", $1/1024}' "$1"; }
printf '%-8s %10s %8s %16s %16s\n' workers evals/s wall_s evolve_peak_MB report_peak_MB
base=""
for n in "${counts[@]}"; do
  /usr/bin/time -f '%M' -o "$work/evolve$n" \
    "$adam" evolve "$config" --out "$work/run$n" --workers "$n" --quiet --no-report >/dev/null
  /usr/bin/time -f '%M' -o "$work/report$n" "$adam" report "$work/run$n" >/dev/null
  rate=$(grep -o '"evaluations_per_second": [0-9.]*' "$work/run$n/run.json" | grep -o '[0-9.]*$')
  wall=$(grep -o '"wall_seconds": [0-9.]*' "$work/run$n/run.json" | grep -o '[0-9.]*$')
  printf '%-8s %10.1f %8.1f %16s %16s\n' "$n" "$rate" "$wall" "$(megabytes "$work/evolve$n")" "$(megabytes "$work/report$n")"
  [ -n "$base" ] || base=$rate
done
echo "ratio to the first: $(awk -v a="$base" -v b="$rate" 'BEGIN{printf "%.2f", b/a}') (last row / first row)"
