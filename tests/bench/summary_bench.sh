#!/usr/bin/env bash
# How long `adam summary` takes for 2 variants x 10 seeds of examples/demo.toml, from the
# finished runs (their reports are not rebuilt): once with every run's report there (the
# stills are copied from them) and once without (the summary draws all 20 stills).
#   tests/bench/summary_bench.sh [TIMES]      (default 3; prints each time and the median)
# The experiment is made once into out/bench-summary/ (about 15 minutes on 2 idle cores,
# reports included) and reused.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
times=${1:-3}
work=$top/out/bench-summary
exp=$work/demo2x10
mkdir -p "$work"
if [ ! -f "$exp/summary/index.html" ]; then
  rm -rf "$exp"
  cat > "$work/demo2x10.toml" <<TOML
name = "demo2x10"
seeds = 10
base = "$top/examples/demo.toml"
[[variant]]
name = "crossover"
[[variant]]
name = "mutation only"
evolution.crossover_rate = 0.0
TOML
  "$adam" experiment "$work/demo2x10.toml" --out "$exp" --quiet >/dev/null
fi

# the median of the wall times of `adam summary`, in seconds
measure() {
  local all=()
  for _ in $(seq 1 "$times"); do
    local start end
    start=$(date +%s%N)
    "$adam" summary "$exp" --out "$work/summary" >/dev/null
    end=$(date +%s%N)
    all+=("$(awk -v ns=$((end - start)) 'BEGIN {print ns / 1e9}')")
  done
  printf '%s\n' "${all[@]}" | sort -n | awk -v label="$1" '{t[NR] = $1} END {
    printf "%-28s", label; for (i = 1; i <= NR; ++i) printf " %6.2f", t[i]; printf "   median %.2f s\n", t[int((NR + 1) / 2)] }'
}

measure "with the runs' reports"
# the same runs with their reports set aside
for report in "$exp"/runs/*/seed-*/report; do mv "$report" "$report.aside"; done
trap 'for r in "$exp"/runs/*/seed-*/report.aside; do mv "$r" "${r%.aside}"; done' EXIT
measure "without reports (20 drawn)"
