#!/usr/bin/env bash
# Blender opens what `lsgrain abrade` writes (docs/dcc.md): headless Blender
# imports the .vdb, lists every level's grid, and meshes A30.0 as docs/dcc.md says. The mesh must be
# ours (lsgrain vdb2mesh, the same OpenVDB mesher) moved by Blender's half voxel: the same vertex
# count, the same enclosed volume, the bounding box shifted by +0.5 voxel on every axis.
# Skips (exit 77) where blender is absent.
# usage: blender_vdb.sh LSGRAIN SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
command -v blender >/dev/null || { echo "SKIP: blender not installed (apt-get install blender)"; exit 77; }
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$bin" abrade "$src/assets/particles/ballast_000.stl" --out "$work/ab" --resolution 30 2>"$work/log" >/dev/null || fail "abrade: $(cat "$work/log")"
vdb=$work/ab/ballast_000.vdb
"$bin" vdb2mesh "$vdb" --grid A30.0 -o "$work/ours.stl" 2>"$work/log" >/dev/null || fail "vdb2mesh: $(cat "$work/log")"
t0=$(date +%s.%N)
blender -b --factory-startup --python-exit-code 5 --python "$src/tests/cli/blender_import.py" -- "$vdb" A30.0 >"$work/blender.log" 2>&1 \
  || fail "blender: $(sed 's/\x1b\[[0-9;]*m//g' "$work/blender.log" | grep -E 'Error|assert|Traceback' | head -5)"
echo "blender: $(awk -v t0="$t0" -v t1="$(date +%s.%N)" 'BEGIN{printf "%.1f s", t1 - t0}')"
grep -E "^(GRID|MESH) " "$work/blender.log"
/usr/bin/python3 - "$work/blender.log" "$work/ours.stl" "$vdb" "$src/scripts" <<'PY' || fail "Blender's mesh is not ours"
import re, sys
import numpy as np
log, ours, vdb, scripts = sys.argv[1:]
text = open(log).read()
grids = re.findall(r"^GRID (\S+) FLOAT loaded=True$", text, re.M)
assert grids == ["A00.0", "A02.5", "A05.0", "A10.0", "A20.0", "A30.0"], grids
m = re.search(r"^MESH verts=(\d+) triangles=(\d+) volume_m3=(\S+) lo=(\S+) hi=(\S+)$", text, re.M)
verts, tris, volume = int(m[1]), int(m[2]), float(m[3])
lo, hi = (np.array([float(x) for x in m[k].split(",")]) for k in (4, 5))
# Our mesh (binary STL: 80-byte header, count, 50 bytes a triangle): volume by the divergence theorem.
data = open(ours, "rb").read()
n = int(np.frombuffer(data, "<u4", 1, 80)[0])
rec = np.frombuffer(data, np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), n, 84)
v = rec["v"].astype(np.float64)
ours_volume = np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6
p = np.unique(v.reshape(-1, 3), axis=0)
nv = len(p)
import subprocess
out = subprocess.run(["/usr/bin/python3", "-c", "import pyopenvdb as v,sys; g=v.read(sys.argv[1],'A30.0'); print(g.transform.voxelSize()[0])", vdb],
                     capture_output=True, text=True)
vx = float(out.stdout) if out.returncode == 0 else None
shift_lo, shift_hi = lo - p.min(0), hi - p.max(0)
print(f"ours: {nv} vertices, {volume:.6e} m^3 in Blender vs {ours_volume:.6e} ours (rel {volume / ours_volume - 1:+.2e}); "
      f"bbox shift {shift_lo} .. {shift_hi} m" + (f" = {shift_lo / vx} voxels (voxel {vx:.4g} m)" if vx else ""))
assert volume > 0, "inward normals: the grid class is not level set"
# Our mesher triangulates the same polygons as Blender's (OpenVDB's volumeToMesh): the same
# vertices (ours: the distinct corners of the STL's triangles) and twice the quads in triangles.
assert verts == nv and tris == n, (verts, nv, tris, n)
# The same vertices, but a curved quad's volume depends on its diagonal, which Blender's loop
# triangulation picks for itself: 2.2e-5 seen at 30 voxels per D_eq (O(1/N^2)); 1e-4 allowed.
assert abs(volume / ours_volume - 1) < 1e-4, (volume, ours_volume)
if vx:  # Blender moves the mesh +0.5 voxel on each axis (docs/dcc.md), to float32 rounding
    assert np.allclose(shift_lo, 0.5 * vx, atol=1e-3 * vx) and np.allclose(shift_hi, 0.5 * vx, atol=1e-3 * vx), (shift_lo, shift_hi, vx)
PY
echo "blender VDB import: ok"
