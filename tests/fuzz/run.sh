#!/usr/bin/env bash
# Runs one fuzz target for a bounded time on a copy of its seed corpus.
#   run.sh FUZZ_BUILD_DIR TARGET SECONDS
# Seeds: examples/ and tests/data/ (the robots or configs there, and every input saved in
# tests/data/fuzz/TARGET/, such as the checkpoint of a small run); the script targets also
# get the words of the language (script.dict). A crash leaves its input in
# FUZZ_BUILD_DIR/crashes/ and exits 1. Each target has its corpus to itself, so it is not
# read back for inputs of other processes (-reload=0). With RUNS set (make fuzz sets it for
# the script target), the target runs until it has executed that many inputs, however long
# that takes (at most an hour), instead of for SECONDS.
set -euo pipefail
build=$1 target=$2 seconds=$3
top=$(cd "$(dirname "$0")/../.." && pwd)
corpus=$build/corpus/$target
mkdir -p "$corpus" "$build/crashes"
options=()
case $target in
  script|simulate) seeds=("$top"/examples/*.adam "$top"/tests/data/*.adam)
                   options=(-dict="$top/tests/fuzz/script.dict") ;;
  config) seeds=("$top"/examples/*.toml) ;;
  checkpoint) seeds=() ;;
  *) echo "unknown fuzz target $target" >&2; exit 2 ;;
esac
for f in "${seeds[@]}" "$top"/tests/data/fuzz/"$target"/*; do
  [ -f "$f" ] && cp "$f" "$corpus/"
done
log=$build/fuzz_$target.log
limit=(-max_total_time="$seconds")
[ -z "${RUNS:-}" ] || limit=(-runs="$RUNS" -max_total_time=3600)
start=$SECONDS
if ! "$build/tests/fuzz/fuzz_$target" "$corpus" "${limit[@]}" -max_len=4096 "${options[@]}" \
      -reload=0 -artifact_prefix="$build/crashes/$target-" -print_final_stats=1 >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "fuzz_$target found a failing input: see $build/crashes/ (add it to tests/data/fuzz/$target/)" >&2
  exit 1
fi
runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
echo "fuzz_$target: $runs inputs in $((SECONDS - start)) s, no failure"
