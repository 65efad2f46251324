#!/usr/bin/env bash
# Configure and build lsgrain (Release) into ${LSGRAIN_BUILD:-build}.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSGRAIN_BUILD:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"
