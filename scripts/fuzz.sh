#!/usr/bin/env bash
# Longer fuzzing run than CI's 60 s: scripts/fuzz.sh [SECONDS per target, default 600] [TARGET...]
# (targets: mesh_stl mesh_obj mesh_ply mesh_off toml vdb checkpoint grading; default all).
# Builds the sanitizer build (scripts/sanitize.sh --build-only), writes the seeds, then runs the
# targets one after another, one process each; the corpus grows in build-asan/tests/fuzz/corpus
# and crashes land in build-asan/tests/fuzz/artifacts (docs/validation.md, "Sanitizers and fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(mesh_stl mesh_obj mesh_ply mesh_off toml vdb checkpoint grading)
scripts/sanitize.sh --build-only
work=${LSGRAIN_ASAN_BUILD:-build-asan}/tests/fuzz
"$work/lsgrain_fuzz_seeds" "$work/seeds" "$PWD"
for t in "${targets[@]}"; do
  echo "== fuzz_$t: $seconds s"
  tests/fuzz/run_fuzzer.sh "$work/fuzz_$t" "$t" "$seconds" "$work"
done
