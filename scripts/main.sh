#!/usr/bin/env bash
# Fresh-machine main job: install missing dependencies, build, then measure the bundled particles
# (assets/particles) and abrade them by Firey's law to 2.5, 5, 10, 20 and 30 % mass loss.
# Results go to ${1:-out}/ (a few minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
bin=${LSGRAIN_BUILD:-build}/apps/lsgrain/lsgrain
out=${1:-out}
mkdir -p "$out"
"$bin" shape assets/particles/*.stl --csv "$out/shape.csv" --json "$out/shape.json"
"$bin" abrade assets/particles/*.stl --out "$out/abrasion"
echo "lsgrain: fresh shapes in $out/shape.csv; abraded levels in $out/abrasion/ (abrasion.csv, one .vdb per particle with grids A00.0 ... A30.0, one mesh per level)"
