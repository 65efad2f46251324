#!/usr/bin/env bash
# lsgrain triaxial with [boundary] kind = "periodic": -j 1 and -j 2 give the same bytes, a run
# killed (SIGKILL) mid-shear and resumed gives the bytes of the uninterrupted one; a cell too small
# for its bodies and a wall-only key are refused in one line, exit 1, no run folder. With
# LSGRAIN_LIGGGHTS: lsgrain-liggghts gives the same bytes on 1, 2 and 4 ranks and after kill -9 and
# --resume; breakage is refused there.
# usage: triaxial_periodic.sh LSGRAIN WORKDIR [LSGRAIN_LIGGGHTS]
set -u
bin=$1; work=$2; drv=${3:-}
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
python3 - <<'EOF' || { echo "FAIL: sphere mesh"; exit 1; }
# An icosphere of radius 10 mm (1280 triangles), outward wound, ASCII STL in metres.
import math
t = (1 + 5 ** 0.5) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
     (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
for _ in range(3):
    mid, g = {}, []
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            p = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
            n = math.sqrt(sum(x * x for x in p))
            v.append(tuple(x / n for x in p)); mid[k] = len(v) - 1
        return mid[k]
    for a, b, c in f:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    f = g
with open("sphere.stl", "w") as o:
    o.write("solid sphere\n")
    for tri in f:
        o.write(" facet normal 0 0 0\n  outer loop\n")
        for i in tri: o.write("   vertex %.9f %.9f %.9f\n" % tuple(0.01 * x for x in v[i]))
        o.write("  endloop\n endfacet\n")
    o.write("endsolid sphere\n")
EOF
pass=0; fail=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }
# 27 spheres in a periodic cell, compression to 100 kPa and 3 % of shear (density scaled).
cat > cell.toml <<'EOF'
[shapes]
files = ["sphere.stl"]
copies = 27
nodes = 400
resolution = 20
[contact]
mode = "deepest"
restitution = 0.5
[specimen]
solid_fraction = 0.15
[boundary]
kind = "periodic"
[isotropic]
tolerance = 0.01
kinetic_ratio = 1e-8
[shear]
strain_rate = 0.02
axial_strain = 0.03
[servo]
max_speed = 0.2
[integration]
local_damping = 0.3
density_scaling = 100.0
[output]
every = 200
checkpoint_every = 1000
contacts_every = 2000
EOF
"$bin" -j 1 triaxial cell.toml --out j1 > j1.log 2>&1 || { bad "-j 1 run: $(tail -2 j1.log)"; }
"$bin" -j 2 triaxial cell.toml --out j2 > j2.log 2>&1 || { bad "-j 2 run: $(tail -2 j2.log)"; }
if diff -r j1 j2 > diff12.txt; then ok "-j 1 and -j 2: the same bytes ($(wc -l < j1/timeseries.csv) rows)"; else bad "-j 1 and -j 2 differ: $(head -3 diff12.txt)"; fi
grep -q '"stage": "done"' j1/summary.json && ok "the run ends done" || bad "summary.json: $(head -c 300 j1/summary.json)"

# wait_for_shear DIR PID: until DIR's time series has a shear row 400 steps past a checkpoint (or PID ended).
wait_for_shear() {
  for _ in $(seq 1 600); do
    awk -F, '$3 == 1 && $2 % 1000 == 400' "$1/timeseries.csv" 2>/dev/null | grep -q . && return
    kill -0 "$2" 2>/dev/null || return
    sleep 0.1
  done
}
# Killed mid-shear (after a checkpoint in shear), then resumed.
"$bin" -j 2 triaxial cell.toml --out killed > killed.log 2>&1 &
pid=$!
wait_for_shear killed $pid
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
if grep -q ',1,' killed/timeseries.csv 2>/dev/null && ! grep -q '"stage": "done"' killed/summary.json; then
  "$bin" -j 2 triaxial cell.toml --out killed --resume > resumed.log 2>&1 || bad "resume: $(tail -2 resumed.log)"
  if diff -r -x '*.log' j1 killed > diffk.txt; then ok "killed in shear at step $(tail -1 killed/timeseries.csv | cut -d, -f2) and resumed: the same bytes"
  else bad "killed and resumed differs: $(head -3 diffk.txt)"; fi
else
  bad "the run was not killed in shear (it ended or never sheared)"
fi

# expect_error NAME PATTERN DIR CMD...: exit 1, one error line matching PATTERN, DIR absent.
expect_error() {
  local name=$1 pattern=$2 dir=$3; shift 3
  "$@" > out.txt 2> err.txt; local rc=$?
  local lines; lines=$(grep -vc 'warning' err.txt)
  if [ $rc -ne 1 ]; then bad "$name: exit $rc: $(cat err.txt)"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines error lines: $(cat err.txt)"; return; fi
  if ! grep -qE "$pattern" err.txt; then bad "$name: '$(cat err.txt)' lacks /$pattern/"; return; fi
  if [ -e "$dir" ]; then bad "$name: $dir was created"; return; fi
  ok "$name: $(cat err.txt)"
}
sed -e 's/^copies = 27/copies = 8/' -e 's/^axial_strain = 0.03/axial_strain = 0.55/' cell.toml > few.toml
expect_error "a cell too small for its bodies" 'few.toml: shapes.copies: 8 bodies make a periodic cell .* m high .* below the .* m' few "$bin" triaxial few.toml --out few
sed -e 's/^restitution = 0.5/restitution = 0.5\nwall_friction = 0.3/' cell.toml > wf.toml
expect_error "a wall-only key" 'wf.toml: contact.wall_friction: a periodic cell has no walls' wf "$bin" triaxial wf.toml --out wf
sed -e 's/^kind = "periodic"/kind = "cylinder"/' cell.toml > kind.toml
expect_error "an unknown boundary" "kind.toml: boundary.kind: unknown value 'cylinder'" kind "$bin" triaxial kind.toml --out kind
if [ -n "$drv" ] && [ -x "$drv" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
  # The LIGGGHTS route (fix lsgrain/cell): the same bytes as lsgrain triaxial on 1, 2 and 4 ranks.
  for np in 1 2 4; do
    mpirun -np $np "$drv" triaxial cell.toml --out lig$np > lig$np.log 2>&1 || bad "lsgrain-liggghts on $np ranks: $(grep -m1 'error\|ERROR' lig$np.log)"
    if diff -rq -x checkpoint.bin -x liggghts j1 lig$np > diffl.txt; then ok "lsgrain-liggghts on $np ranks: the same bytes as lsgrain triaxial"
    else bad "lsgrain-liggghts on $np ranks differs: $(head -3 diffl.txt | tr '\n' ' ')"; fi
  done
  # Killed (SIGKILL) after a checkpoint in shear on 2 ranks, resumed from its LIGGGHTS restart.
  mpirun -np 2 "$drv" triaxial cell.toml --out ligk > ligk.log 2>&1 &
  pid=$!
  wait_for_shear ligk $pid
  kill -9 $pid 2>/dev/null; pkill -9 -f "$drv triaxial cell.toml --out ligk"; wait $pid 2>/dev/null
  if grep -q ',1,' ligk/timeseries.csv 2>/dev/null && ! grep -q '"stage": "done"' ligk/summary.json; then
    step=$(tail -1 ligk/timeseries.csv | cut -d, -f2)
    mpirun -np 2 "$drv" triaxial cell.toml --out ligk --resume > ligk2.log 2>&1 || bad "lsgrain-liggghts resume: $(grep -m1 'error\|ERROR' ligk2.log)"
    if diff -rq -x checkpoint.bin -x liggghts -x '*.log' j1 ligk > diffk2.txt; then ok "lsgrain-liggghts killed in shear at step $step and resumed: the same bytes"
    else bad "lsgrain-liggghts killed and resumed differs: $(head -3 diffk2.txt | tr '\n' ' ')"; fi
  else
    bad "lsgrain-liggghts: the run was not killed in shear (it ended or never sheared)"
  fi
  # Breakage (walls): refused on the LIGGGHTS route too, one line, no run folder.
  sed -e 's/^kind = "periodic"/kind = "walls"/' cell.toml > brk.toml
  printf '[breakage]\nenabled = true\n' >> brk.toml
  mpirun -np 1 "$drv" triaxial brk.toml --out ligb > ligb.log 2>&1; rc=$?
  n=$(grep -c "error:" ligb.log)
  if [ $rc -ne 0 ] && [ "$n" -eq 1 ] && grep -q "breakage.enabled: grain breakage runs on lsgrain's own engine only" ligb.log && [ ! -e ligb ]; then
    ok "lsgrain-liggghts with breakage: exit $rc, $(grep 'error:' ligb.log)"
  else bad "lsgrain-liggghts with breakage: rc $rc, $n error lines: $(head -5 ligb.log | tr '\n' ' ')"; fi
fi
echo "triaxial_periodic: $pass passed, $fail failed"
[ $fail -eq 0 ]
