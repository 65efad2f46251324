#!/usr/bin/env bash
# Fresh-machine test command: install missing dependencies, build, run the test suite.
# Long validations (ctest label "long") run only with LSGRAIN_LONG=1.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
cd "${LSGRAIN_BUILD:-build}"
if [ "${LSGRAIN_LONG:-0}" = 1 ]; then ctest --output-on-failure -j 2
else ctest --output-on-failure -j 2 -LE long; fi
