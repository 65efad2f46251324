#!/usr/bin/env bash
# Abrasion benchmark: lsgrain's FireyFlow against the two baselines in ../shared/bench/abrasion
# (dense numpy dense_ref.py, straightforward OpenVDB vdb_ref), all in this one invocation, on the
# same particle (unit cube rounded by r = 0.15, D/dx = 50, to 30 % mass loss), 2 threads.
# Prints wall time, steps and voxel updates per second of each, the ratios, and the shapes'
# symmetric-difference volume against each baseline at every level.
# usage: scripts/bench_abrade.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/apps/lsgrain/lsgrain
ref=$(pwd)/../shared/bench/abrasion
[ -d "$ref" ] || { echo "bench_abrade: $ref is absent"; exit 1; }
work=$(mktemp -d /tmp/lsgrain-bench-XXXX)
cp -r "$ref"/. "$work"/
( cd "$work" && mkdir -p build && cd build && cmake .. -DCMAKE_BUILD_TYPE=Release >/dev/null && make >/dev/null )
echo "== lsgrain (2 threads, 3 runs: the median counts)"
for k in 1 2 3; do "$bin" -j 2 bench abrade --out "$work/ours.vdb" | tee "$work/ours$k.txt" | grep RESULT; done
grep -h "RESULT lsgrain" "$work"/ours[123].txt | sort -t= -k4 -n | sed -n 2p > "$work/ours.txt"
echo "median: $(cat "$work/ours.txt")"
echo "== lsgrain with OpenVDB's LevelSetTracker instead of our redistancing (--openvdb-tracker)"
"$bin" -j 2 bench abrade --openvdb-tracker --out "$work/ours_tracker.vdb" | tee "$work/ours_tracker.txt" | grep RESULT
echo "== vdb_ref flow --hw 5 --beta 3 --gamma 4 --track-every 10 (2 threads)"
"$work/build/vdb_ref" flow --hw 5 --beta 3 --gamma 4 --track-every 10 --threads 2 --out "$work/vdb.vdb" | tee "$work/vdb.txt" | grep RESULT
echo "== dense_ref.py (numpy, one core)"
( cd "$work" && /usr/bin/python3 dense_ref.py --save dense.npz ) | tee "$work/dense.txt" | grep -E "RESULT|%  step"
# dense snapshots -> VDB on the same lattice (voxel (i,j,k) = array [i,j,k])
/usr/bin/python3 - "$work/dense.npz" "$work/dense.vdb" <<'PY'
import sys, numpy as np, pyopenvdb as vdb
d = np.load(sys.argv[1]); grids = []
for name in d.files:
    if not name.startswith("phi_"): continue
    g = vdb.FloatGrid(background=float(5 * d["dx"]))
    g.copyFromArray(d[name].astype(np.float32), ijk=(0, 0, 0), tolerance=0)
    g.transform = vdb.createLinearTransform(voxelSize=float(d["dx"]))
    g.gridClass = vdb.GridClass.LEVEL_SET
    g.name = "loss_%d" % int(name[4:])
    grids.append(g)
vdb.write(sys.argv[2], grids=grids)
PY
# vdb_ref names its grids loss_25 ... loss_300 (per mille); ours and the dense ones use the same.
echo "== shapes: lsgrain vs vdb_ref";   "$bin" bench compare "$work/ours.vdb" "$work/vdb.vdb"
echo "== shapes: lsgrain vs dense_ref"; "$bin" bench compare "$work/ours.vdb" "$work/dense.vdb"
echo "== shapes: lsgrain vs lsgrain --openvdb-tracker"; "$bin" bench compare "$work/ours.vdb" "$work/ours_tracker.vdb"
tracker=$(sed -n 's/.*wall=\([0-9.]*\)s.*/\1/p' "$work/ours_tracker.txt")
ours=$(sed -n 's/.*wall=\([0-9.]*\)s.*/\1/p' "$work/ours.txt")
vdbw=$(grep RESULT "$work/vdb.txt" | sed -n 's/.*wall_median=\([0-9.]*\)s.*/\1/p')
dense=$(sed -n 's/.*wall_median=\([0-9.]*\)s.*/\1/p' "$work/dense.txt")
awk -v o="$ours" -v t="$tracker" -v v="$vdbw" -v d="$dense" 'BEGIN { printf "RESULT wall lsgrain %.2f s (with LevelSetTracker %.2f s), vdb_ref %.2f s, dense %.2f s; ratio vdb_ref/lsgrain %.2fx (target >= 5), dense/lsgrain %.2fx (target >= 30)\n", o, t, v, d, v / o, d / o }'
echo "(work files in $work)"
