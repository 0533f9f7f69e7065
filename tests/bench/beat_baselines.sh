#!/usr/bin/env bash
# Over several seeds of a config, does the best evolved robot beat both hand-made
# baselines (the caterpillar and the quadruped, measured under the same settings)?
#   tests/bench/beat_baselines.sh [CONFIG] [SEEDS] [FIRST]   (default: examples/paper.toml, 10, 1)
# Seeds FIRST to FIRST + SEEDS - 1 are run.
# Prints one row per seed and the count; the run folders go to out/seeds/.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
config=${1:-$top/examples/paper.toml}
seeds=${2:-10}
first=${3:-1}
out=$top/out/seeds
mkdir -p "$out"
printf '%-5s %10s %12s %10s %6s %9s\n' seed best caterpillar quadruped beats wall_s
wins=0
for seed in $(seq "$first" $((first + seeds - 1))); do
  cfg=$out/seed$seed.toml
  sed "s/^seed = .*/seed = $seed/" "$config" > "$cfg"
  dir=$out/$(basename "$config" .toml)-$seed
  rm -rf "$dir"
  "$adam" evolve "$cfg" --out "$dir" --quiet >/dev/null
  read -r best cat quad wall < <(python3 - "$dir/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(j["best"]["fitness"], j["baselines"]["caterpillar"]["fitness"], j["baselines"]["quadruped"]["fitness"], j["wall_seconds"])
PY
)
  beats=$(awk -v b="$best" -v c="$cat" -v q="$quad" 'BEGIN{print (b>c && b>q) ? "yes" : "no"}')
  [ "$beats" = yes ] && wins=$((wins + 1))
  printf '%-5s %10.3f %12.3f %10.3f %6s %9.0f\n' "$seed" "$best" "$cat" "$quad" "$beats" "$wall"
done
echo "the best robot beats both baselines in $wins of $seeds seeds"
