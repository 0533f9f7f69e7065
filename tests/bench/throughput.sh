#!/usr/bin/env bash
# Evaluations per second of the same evolution at the current physics and at the earlier
# defaults, in one go: the config as it is (robust evaluations included), then the same
# config with dt 0.01, the servo, contacts and stops of before the convergence study
# (docs/physics.md; the same values as earlier_defaults() in tests/bench/sim_bench.cpp)
# and one evaluation per robot. The rate is the evolution's alone: the evaluations of the
# last iteration of log.csv over its wall time, without the hall of fame's verification.
#   tests/bench/throughput.sh [CONFIG] [ITERATIONS]   (default: examples/paper.toml, its own)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
config=${1:-$top/examples/paper.toml}
iterations=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cp "$config" "$work/now.toml"
[ -z "$iterations" ] || sed -i "s/^iterations = [0-9]*/iterations = $iterations/" "$work/now.toml"
cp "$work/now.toml" "$work/earlier.toml"
earlier=(robust_evaluations=1 dt=0.01 self_friction=1.0 motor_stiffness=5.0 motor_damping=0.05 speed_limit=20.0
         contact_erp=0.2 contact_layer=0.0005 stop_erp=0.2 stop_cfm=1e-06)
for kv in "${earlier[@]}"; do
  key=${kv%%=*} value=${kv#*=}
  sed -i "s/^$key = [^ ]*/$key = $value/" "$work/earlier.toml"
  # a config without the key would measure something else
  grep -q "^$key = $value\( \|$\)" "$work/earlier.toml" || { echo "throughput.sh: $config has no '$key' line" >&2; exit 1; }
done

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
