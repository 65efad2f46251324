#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS on its corpus: WORK/corpus/NAME (new inputs go there),
# the seeds (WORK/seeds/NAME, from lsgrain_fuzz_seeds) and tests/fuzz/regressions/NAME (every
# input that once crashed; all replayed first). Crashes land in WORK/artifacts/. LSGRAIN_FUZZ_ARGS
# adds libFuzzer flags (ctest: -seed=1, so a CI run replays the same inputs).
# Usage: run_fuzzer.sh BINARY NAME SECONDS WORK
set -euo pipefail
bin=$1 name=$2 seconds=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/corpus/$name" "$work/artifacts"
dirs=("$work/corpus/$name")
for d in "$work/seeds/$name" "$here/regressions/$name"; do [ -d "$d" ] && dirs+=("$d"); done
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/sanitizer_suppressions/lsan.txt:print_suppressions=0}
exec "$bin" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/$name-" ${LSGRAIN_FUZZ_ARGS:-} "${dirs[@]}"
