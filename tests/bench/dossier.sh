#!/usr/bin/env bash
# The cost of a robot dossier and of a run's report: wall time, peak memory and the size
# of what they write. The goals: a 10-module robot's dossier in <= 15 s and <= 10 MB on
# 2 cores; the report of `make demo`'s run in <= 60 s.
#   tests/bench/dossier.sh [RUN_DIR]   (RUN_DIR: a finished run, e.g. out/demo; optional)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${ADAM:-$top/build/adam}
[ -x "$adam" ] || { echo "dossier.sh: no executable $adam (build the adam target first)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

measure() {  # name, output folder, arguments...
  local name=$1 out=$2
  shift 2
  /usr/bin/time -f '%e %M' -o "$work/time" "$adam" "$@" > /dev/null
  read -r seconds kb < "$work/time"
  printf '%-32s %8s s %8.0f MB peak %8.1f MB written\n' "$name" "$seconds" "$((kb / 1024))" \
    "$(du -sk "$out" | awk '{print $1 / 1024}')"
}

printf '%s, %s CPUs\n' "$("$adam" --version)" "$(nproc)"
for robot in quadruped snake caterpillar; do
  modules=$("$adam" check --modules "$top/examples/$robot.adam" | grep -c '^ *[0-9]')
  measure "inspect $robot ($modules modules)" "$work/$robot" inspect "$top/examples/$robot.adam" --out "$work/$robot"
done
if [ $# -ge 1 ]; then
  cp -r "$1" "$work/run"
  measure "report $(basename "$1")" "$work/run/report" report "$work/run"
  measure "report $(basename "$1") --no-timelapse" "$work/run/report" report "$work/run" --no-timelapse
  measure "report $(basename "$1") --dossiers 5" "$work/run/report" report "$work/run" --dossiers 5
  measure "report $(basename "$1") --no-dossiers" "$work/run/report" report "$work/run" --no-dossiers
  # five dossiers made by the report's workers, then one after the other by `adam
  # inspect` (one process, drawing with llvmpipe's threads), twice, interleaved
  ids=$(ls "$work/run/hall_of_fame" | head -5 | sed 's/.*_id0*\([0-9]*\)\.adam/\1/')
  for round in 1 2; do
    start=$(date +%s.%N)
    "$adam" report "$work/run" --no-timelapse --dossiers 5 > /dev/null
    with=$(echo "$(date +%s.%N) - $start" | bc)
    start=$(date +%s.%N)
    "$adam" report "$work/run" --no-timelapse --no-dossiers > /dev/null
    for id in $ids; do "$adam" inspect "$work/run" --id "$id" --out "$work/alone_$id" > /dev/null; done
    alone=$(echo "$(date +%s.%N) - $start" | bc)
    printf 'round %s: 5 dossiers in the report %6.1f s, one by one %6.1f s: %.2fx\n' "$round" "$with" "$alone" \
      "$(echo "$alone / $with" | bc -l)"
  done
fi
