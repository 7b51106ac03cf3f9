#!/usr/bin/env bash
# Runs one mission over a range of seeds and prints a JSON array of their summaries (success,
# errors, timings, perception figures) — the seed sweeps quoted in the README and the issue notes.
# Usage: scripts/mission_sweep.sh MISSION FIRST_SEED LAST_SEED [OUT_DIR] [-- extra run options]
# Example: scripts/mission_sweep.sh laser-pick-place 1 6 out/sweep > sweep.json
# MARIONETTE_BIN=FILE runs that binary instead of build/apps/marionette/marionette.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 3 ]; then
  echo "usage: $0 MISSION FIRST_SEED LAST_SEED [OUT_DIR] [-- extra run options]" >&2
  exit 2
fi
mission=$1 first=$2 last=$3
shift 3
out=out/sweep
if [ $# -gt 0 ] && [ "$1" != "--" ]; then out=$1; shift; fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
bin=${MARIONETTE_BIN:-./build/apps/marionette/marionette}  # MARIONETTE_BIN: a copy, so that rebuilding meanwhile does not mix binaries
mkdir -p "$out"
[ -x "$bin" ] || { echo "$0: $bin not built (run scripts/setup.sh first)" >&2; exit 1; }
echo "["
for ((seed = first; seed <= last; ++seed)); do
  dir="$out/$mission-$seed"
  if ! "$bin" run "$mission" --out "$dir" --seed "$seed" "$@" >"$dir.log" 2>&1 && [ ! -f "$dir/summary.json" ]; then
    echo "$0: $mission seed $seed did not run, see $dir.log" >&2
    exit 1
  fi
  cat "$dir/summary.json"
  [ "$seed" -lt "$last" ] && echo ","
done
echo "]"
