#!/usr/bin/env bash
# Start-up of adam's commands: wall time (hyperfine, mean ± sd over many runs), peak
# memory (/usr/bin/time, the largest resident set) and the shared libraries each command
# maps (glibc's LD_DEBUG=files lists every object the loader maps, dlopen included).
#   tests/bench/startup.sh [ADAM]        (default: build/adam; ADAM=... works too)
# The goals: --version, check and fmt in <= 20 ms and <= 20 MB.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
adam=${1:-${ADAM:-$top/build/adam}}
[ -x "$adam" ] || { echo "startup.sh: no executable $adam (build the adam target first)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
robot=$top/examples/quadruped.adam

# name | arguments (the fast commands run many times, the media ones fewer)
commands=(
  "version|--version"
  "check|check $robot"
  "fmt|fmt $robot"
  "simulate|simulate $robot --seconds 1"
  "simulate --video|simulate $robot --seconds 1 --video $work/movie.mp4"
  "render|render $robot --png $work/picture.png"
)

printf '%-18s %20s %12s %10s\n' command "wall ms (mean ± sd)" "peak RSS MB" libraries
for entry in "${commands[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  case $name in
    version|check|fmt|simulate) runs=(--warmup 5 --min-runs 40) ;;
    *) runs=(--warmup 1 --min-runs 10) ;;
  esac
  # shellcheck disable=SC2086  # the arguments are split on purpose
  hyperfine -N "${runs[@]}" --export-csv "$work/h.csv" "$adam $args" >/dev/null 2>&1 || {
    echo "startup.sh: '$adam $args' failed" >&2
    exit 1
  }
  # command,mean,stddev,... in s
  wall=$(awk -F, 'NR == 2 {printf "%.1f ± %.1f", $2 * 1000, $3 * 1000}' "$work/h.csv")
  # shellcheck disable=SC2086
  /usr/bin/time -f '%M' -o "$work/rss" "$adam" $args >/dev/null 2>&1
  rss=$(awk '{printf "%.1f", $1/1024}' "$work/rss")
  rm -f "$work"/ld.*
  # shellcheck disable=SC2086
  LD_DEBUG=files LD_DEBUG_OUTPUT="$work/ld" "$adam" $args >/dev/null 2>&1
  libraries=$(cat "$work"/ld.* | grep -c 'generating link map' || true)
  printf '%-18s %20s %12s %10s\n' "$name" "$wall" "$rss" "$libraries"
done
echo "(libraries: shared objects the loader maps, adam itself, ld.so and the vdso not counted)"
