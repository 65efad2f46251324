#!/usr/bin/env bash
# Our VDB files open in other readers: OpenVDB's vdb_print and pyopenvdb (Debian's
# libopenvdb-tools, python3-openvdb), and Blender when installed. Each reader that is absent is
# skipped with a message; exit 77 (ctest "skipped") when none is there.
# usage: vdb_readers.sh LSGRAIN WORKDIR
set -u
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
pass=0; fail=0; ran=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }
"$bin" generate --out "$work" --count 1 --seed 5 2>/dev/null || { echo "FAIL: generate"; exit 1; }
"$bin" mesh2vdb "$work/ballast_000.stl" -o "$work/p.vdb" --name stone 2>"$work/log" || { cat "$work/log"; exit 1; }
"$bin" shape "$work/ballast_000.stl" --json "$work/shape.json" 2>/dev/null || exit 1
active=$(sed -n 's/.* \([0-9]*\) active voxels.*/\1/p' "$work/log")

if command -v vdb_print >/dev/null; then
  ran=1
  out=$(vdb_print -l "$work/p.vdb" 2>&1)
  commas=$(echo "$active" | sed ':a;s/\B[0-9]\{3\}\>/,&/;ta')
  if echo "$out" | grep -q "class: level set" && echo "$out" | grep -q "^Name: stone" \
     && echo "$out" | grep -q "lsgrain_deq_m" && echo "$out" | grep -qE "Number of active voxels: +$commas\$"; then
    ok "vdb_print reads grid 'stone', level set, lsgrain metadata, $active active voxels"
  else bad "vdb_print: $out"; fi
else echo "skip vdb_print: not installed (apt-get install libopenvdb-tools)"; fi

if /usr/bin/python3 -c "import pyopenvdb" 2>/dev/null; then
  ran=1
  if /usr/bin/python3 - "$work/p.vdb" "$work/shape.json" "$active" <<'PY'
import json, math, sys
import pyopenvdb as vdb
path, shape, active = sys.argv[1], json.load(open(sys.argv[2]))["lsgrain_shape"][0], int(sys.argv[3])
grids, filemeta = vdb.readAll(path)
assert len(grids) == 1, grids
g = grids[0]
assert g.name == "stone", g.name
assert g.gridClass == vdb.GridClass.LEVEL_SET, g.gridClass
m = g.metadata
deq = m["lsgrain_deq_m"]
assert m["lsgrain_resolution"] == 50 and m["lsgrain_units"] == "m" and "lsgrain_version" in m, m
# voxel = D_eq / N, D_eq as measured by `lsgrain shape` (relative 1e-3: shape's D_eq is from the
# level set, the grid's from the exact mesh volume)
vx = g.transform.voxelSize()[0]
assert abs(vx - deq / 50) < 1e-12, (vx, deq)
assert abs(deq / shape["deq_m"] - 1) < 1e-3, (deq, shape["deq_m"])
assert g.activeVoxelCount() == active, (g.activeVoxelCount(), active)
# positive outside, negative at the centroid
acc = g.getConstAccessor()
c = shape["centroid_m"]
ijk = tuple(int(round(x / vx)) for x in c)
assert acc.getValue(ijk) < 0, acc.getValue(ijk)
far = tuple(i + 200 for i in ijk)
assert acc.getValue(far) > 0 and abs(acc.getValue(far) - g.background) < 1e-9
print("pyopenvdb: name, class, metadata, voxel size, active count, signs all agree")
PY
  then ok "pyopenvdb"; else bad "pyopenvdb"; fi
else echo "skip pyopenvdb: /usr/bin/python3 cannot import it (apt-get install python3-openvdb)"; fi

# Round trip through our own mesher: the iso-surface encloses the same volume.
"$bin" vdb2mesh "$work/p.vdb" -o "$work/back.ply" 2>/dev/null && "$bin" shape "$work/back.ply" --json "$work/back.json" 2>/dev/null
if /usr/bin/env python3 - "$work/shape.json" "$work/back.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["lsgrain_shape"][0]; b = json.load(open(sys.argv[2]))["lsgrain_shape"][0]
# re-voxelising the iso-surface at its own D_eq/50: volumes agree within 0.5 %
assert abs(b["volume_m3"] / a["volume_m3"] - 1) < 5e-3, (a["volume_m3"], b["volume_m3"])
PY
then ok "vdb2mesh round trip keeps the volume within 0.5 %"; else bad "vdb2mesh round trip"; fi

shared=$(cd "$(dirname "$0")/../../.." && pwd)/shared/bench/clients
if command -v blender >/dev/null && [ -x "$shared/blender_vdb_check.sh" ]; then
  if "$shared/blender_vdb_check.sh" "$work/p.vdb" > "$work/blender.log" 2>&1; then ok "blender imports and meshes it"; else bad "blender: $(tail -3 "$work/blender.log")"; fi
else echo "skip blender: not installed"; fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ] || exit 1
[ $ran -eq 1 ] || exit 77
