#!/usr/bin/env bash
# Fresh-machine main job: install missing dependencies, build, and run lsgrain on the bundled
# particles in assets/particles. Results go to ${1:-out}/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
bin=${LSGRAIN_BUILD:-build}/apps/lsgrain/lsgrain
out=${1:-out}
mkdir -p "$out/vdb" "$out/mesh"
"$bin" shape assets/particles/*.stl --csv "$out/shape.csv" --json "$out/shape.json"
for f in assets/particles/*.stl; do
  stem=$(basename "$f" .stl)
  "$bin" mesh2vdb "$f" -o "$out/vdb/$stem.vdb"
  "$bin" vdb2mesh "$out/vdb/$stem.vdb" -o "$out/mesh/$stem.ply" 2>/dev/null
done
echo "lsgrain: shape table $out/shape.csv (and .json), level sets in $out/vdb/, their surfaces in $out/mesh/"
