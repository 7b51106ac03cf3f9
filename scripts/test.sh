#!/usr/bin/env bash
# Sets up and builds Marionette, then runs the whole test suite (unit + integration).
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
ctest --test-dir build --output-on-failure -j"${MARIONETTE_JOBS:-2}" "$@"
