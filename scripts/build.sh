#!/usr/bin/env bash
# Configure and build lsgrain (Release) into ${LSGRAIN_BUILD:-build}: every target, or the named ones
# (scripts/main.sh builds only the lsgrain command).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSGRAIN_BUILD:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ $# -gt 0 ]; then cmake --build "$build" -j "$(nproc)" --target "$@"
else cmake --build "$build" -j "$(nproc)"; fi
