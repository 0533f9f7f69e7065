#!/usr/bin/env bash
# Which of MuJoCo's numbers the cross-check's verdict depends on: the examples (default
# settings) and each run's hall of fame (its settings), run by bench_mujoco_crosscheck at
# several MuJoCo steps and contact time constants (solref; MuJoCo's default is 0.02 s).
# Prints one Markdown row per set and setting: the median of MuJoCo's distance over
# Adam's, how many robots are within a factor 4/3 of Adam's distance, and the deepest a
# cube sank into MuJoCo's ground. The last settings but two are the export's own
# (docs/export.md); the two after it halve its step, then its time constant.
#   tests/bench/mujoco_convergence.sh [RUN_DIR...]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
check=${BUILD:-$top/build}/tests/bench_mujoco_crosscheck
settings=(
  "step=0.005 solref=0.02"
  "step=0.0005 solref=0.02"
  "step=0.005 solref=0.01"
  ""
  "step=0.00025 solref=0.002"
  "step=0.00025 solref=0.001"
)
row() {  # NAME CONFIG SETTING ROBOTS...
  local name=$1 config=$2 setting=$3
  shift 3
  local args=()
  [ -n "$config" ] && args+=(--config "$config")
  for o in $setting; do args+=(--mujoco "$o"); done
  # columns: robot, modules, Adam, MuJoCo, ratio, heading, sink; sorted by the ratio
  "$check" "${args[@]}" "$@" | tail -n +3 | awk -F'|' '{ print $6 + 0, $8 + 0 }' | sort -g |
    awk -v name="$name" -v setting="${setting:-as exported}" '
      { r[NR] = $1; if ($2 > sink) sink = $2; if ($1 >= 0.75 && $1 <= 4 / 3) near++ }
      END {
        median = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
        printf "| %s | %s | %.2f | %d of %d | %.1f |\n", name, setting, median, near, NR, sink
      }'
}
echo "| robots | MuJoCo | median MuJoCo / Adam | within 4/3 | deepest sink mm |"
echo "|---|---|---|---|---|"
for s in "${settings[@]}"; do row examples "" "$s" "$top"/examples/*.adam; done
for run in "$@"; do
  for s in "${settings[@]}"; do row "$(basename "$run")" "$run/config.toml" "$s" "$run"/hall_of_fame/*.adam; done
done
