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
fi
