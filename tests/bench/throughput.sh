#!/usr/bin/env bash
# Evaluations per second of the same evolution at the current physics and at the earlier
# defaults, in one go: the config as it is (robust evaluations included), then the same
# config with every key of tests/bench/earlier_defaults.toml (dt 0.01, the servo, contacts
# and stops of before the convergence study of docs/physics.md, one evaluation per robot;
# bench_sim reads the same file). The rate is the evolution's alone: the evaluations of the
# last iteration of log.csv over its wall time, without the hall of fame's verification.
#   tests/bench/throughput.sh [CONFIG] [ITERATIONS]   (default: examples/paper.toml, its own)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
config=${1:-$top/examples/paper.toml}
iterations=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# sets KEY = VALUE in FILE; a config without the key would measure something else
set_key() {
  sed -i "s/^$2 = [^ ]*/$2 = $3/" "$1"
  grep -q "^$2 = $3\( \|\$\)" "$1" || { echo "throughput.sh: $config has no '$2' line" >&2; exit 1; }
}

cp "$config" "$work/now.toml"
[ -z "$iterations" ] || set_key "$work/now.toml" iterations "$iterations"
cp "$work/now.toml" "$work/earlier.toml"
while read -r key _ value; do
  set_key "$work/earlier.toml" "$key" "$value"
done < <(grep -E '^[a-z_]+ = ' "$top/tests/bench/earlier_defaults.toml")

printf '%-9s %11s %8s %9s %13s %9s\n' physics evaluations wall_s evals/s mean_modules best_m
declare -A rate
for arm in now earlier; do
  "$adam" evolve "$work/$arm.toml" --out "$work/$arm" --quiet --no-report >/dev/null
  # the last row of log.csv: iteration,evaluations,best,median,mean,worst,mean_modules,...,wall_seconds
  read -r evaluations wall modules best < <(tail -1 "$work/$arm/log.csv" | awk -F, '{print $2, $NF, $7, $3}')
  rate[$arm]=$(awk -v e="$evaluations" -v w="$wall" 'BEGIN{printf "%.2f", e / w}')
  printf '%-9s %11d %8.1f %9.2f %13.2f %9.3f\n' "$arm" "$evaluations" "$wall" "${rate[$arm]}" "$modules" "$best"
done
echo "evaluations per second now / earlier: $(awk -v a="${rate[now]}" -v b="${rate[earlier]}" 'BEGIN{printf "%.2f", a / b}')"
