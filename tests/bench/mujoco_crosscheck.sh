#!/usr/bin/env bash
# The same gaits in two engines: the examples (under the default settings) and the hall
# of fame of an evolution run (under the run's settings), each simulated by Adam and,
# exported as MJCF, by MuJoCo under Adam's control law; one Markdown table each.
#   tests/bench/mujoco_crosscheck.sh [RUN_DIR]
# Without RUN_DIR, examples/demo.toml is evolved into a temporary folder first (about 2 minutes).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$top/build}
check=$build/tests/bench_mujoco_crosscheck
run=${1:-}
if [ -z "$run" ]; then
  run=$(mktemp -d)/demo
  trap 'rm -rf "$(dirname "$run")"' EXIT
  "$build/adam" evolve "$top/examples/demo.toml" --out "$run" --no-report -q
fi
echo "examples, default settings:"
echo
"$check" "$top"/examples/*.adam
echo
echo "hall of fame of $(basename "$run"), its settings:"
echo
"$check" --config "$run/config.toml" "$run"/hall_of_fame/*.adam
