#!/usr/bin/env bash
# Sets up and builds Marionette, then plays the main mission with its report and video.
# Usage: scripts/demo.sh [mission] [out-dir]     (defaults: reach-demo, out/<mission>)
set -euo pipefail
cd "$(dirname "$0")/.."
MISSION="${1:-reach-demo}"
OUT="${2:-out/$MISSION}"
scripts/setup.sh build
./build/apps/marionette/marionette run "$MISSION" --out "$OUT" --video
echo "report: $(pwd)/$OUT/report.html"
