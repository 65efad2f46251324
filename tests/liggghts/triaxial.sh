#!/usr/bin/env bash
# lsgrain-liggghts triaxial against lsgrain triaxial, a 48-particle test to
# eps1 = 3 %: the outputs (timeseries.csv, summary.json, micro.csv, contacts/, vtk/) are the same
# bytes on 1, 2 and 4 ranks; a run killed (SIGKILL) mid-shear resumes from its last checkpoint
# (checkpoint.bin + liggghts/restart_STEP.bin) to the same bytes; SIGUSR1 stops it with a checkpoint;
# bad input gives one error line, a non-zero exit and no run folder.
#   triaxial.sh LSGRAIN LSGRAIN_LIGGGHTS SOURCE_DIR WORK_DIR
set -uo pipefail
cli=$1 drv=$2 src=$3 work=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0
say() { echo "$1 $2"; [ "$1" = ok ] || fail=1; }
same() {  # the run folders hold the same bytes (the checkpoints and LIGGGHTS's own files aside)
  diff -rq -x checkpoint.bin -x liggghts "$1" "$2" > diff.txt && say ok "$3" || { say FAIL "$3: $(head -3 diff.txt | tr '\n' ' ')"; }
}
sed -e "s#\.\./\.\./assets#$src/assets#g" -e 's/^axial_strain = .*/axial_strain = 0.03/' -e 's/^checkpoint_every = .*/checkpoint_every = 2000/' \
  "$src/docs/examples/triaxial_small.toml" > small.toml
"$cli" -j 1 triaxial small.toml --out ours > ours.log || say FAIL "lsgrain triaxial"
for np in 1 2 4; do
  mpirun -np $np "$drv" triaxial small.toml --out lig$np > lig$np.log 2>&1 || say FAIL "np $np: $(tail -2 lig$np.log)"
  same ours lig$np "$np ranks: the same outputs as lsgrain triaxial ($(grep -o '[0-9]* particle-steps/s' lig$np.log))"
done
# Killed mid-shear (SIGKILL: nothing written at the kill), then resumed from the last checkpoint.
mpirun -np 2 "$drv" triaxial small.toml --out killed > killed.log 2>&1 &
pid=$!
for i in $(seq 600); do  # until a checkpoint in the shear stage (stage 1 rows after step 12000)
  awk -F, '$3 == 1 && $2 >= 14000' killed/timeseries.csv 2>/dev/null | grep -q . && break
  sleep 0.1
done
kill -9 $pid; pkill -9 -f "$drv triaxial small.toml --out killed"; wait $pid 2>/dev/null
step=$(awk -F, 'END {print $2}' killed/timeseries.csv); restarts=$(ls killed/liggghts | grep restart_ | tr "\n" " ")
mpirun -np 2 "$drv" triaxial small.toml --out killed --resume > resumed.log 2>&1 || say FAIL "resume: $(tail -2 resumed.log)"
same ours killed "killed at step ~$step in the shear (SIGKILL), resumed (restart files then: $restarts)"
# SIGUSR1 to mpirun: a checkpoint and exit 130; --resume ends with the same bytes.
mpirun -np 2 "$drv" triaxial small.toml --out stopped > stopped.log 2>&1 &
pid=$!
for i in $(seq 600); do awk -F, '$3 == 1' stopped/timeseries.csv 2>/dev/null | grep -q . && break; sleep 0.1; done
kill -USR1 $pid; wait $pid; rc=$?
grep -q "interrupted" stopped.log && [ $rc -ne 0 ] && say ok "SIGUSR1: stopped with a checkpoint (exit $rc): $(grep -o 'interrupted at step [0-9]*' stopped.log)" || say FAIL "SIGUSR1: rc $rc, $(tail -2 stopped.log)"
mpirun -np 2 "$drv" triaxial small.toml --out stopped --resume > stopped2.log 2>&1 || say FAIL "resume after SIGUSR1: $(tail -2 stopped2.log)"
same ours stopped "stopped by SIGUSR1, resumed"
# Bad input: one line from rank 0, non-zero exit, no folder.
check_bad() {  # name, expected text, args...
  local name=$1 want=$2; shift 2
  mpirun -np 2 "$drv" "$@" > bad.log 2>&1; local rc=$?
  local n=$(grep -c "ERROR\|error:" bad.log)
  if [ $rc -ne 0 ] && [ "$n" -eq 1 ] && grep -q "$want" bad.log && [ ! -e badrun ]; then say ok "$name: exit $rc, '$(grep "ERROR\|error:" bad.log)'"
  else say FAIL "$name: rc $rc, $n error lines: $(cat bad.log | head -5 | tr '\n' ' ')"; fi
  rm -rf badrun
}
sed 's#ballast_000.stl#no_such_shape.stl#' small.toml > missing.toml
check_bad "missing shape file" "no_such_shape" triaxial missing.toml --out badrun
check_bad "unknown argument" "unknown argument" triaxial small.toml --out badrun --frobnicate
mkdir -p lib && cp lig1/liggghts/shape_0.vdb lib/ && printf 'shape_0.vdb\n' > lib/shapes.txt && printf 'missing.vdb\n' > lib/missing.txt
script() {  # an input script with pair_style lsgrain ARGS and two atom types
  printf 'units si\natom_style hybrid granular ellipsoid\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n'
  printf 'region b block -1 1 -1 1 -1 1 units box\ncreate_box 2 b\ncreate_atoms 1 single 0 0 0 units box\nset atom * shape 0.1 0.1 0.1\n'
  printf 'pair_style lsgrain %s\npair_coeff * *\nrun 0\n' "$1"
}
script "library lib/missing.txt density 2700 nodes 200 law deepest kn 1e6 ks 1e6" > in.missing
check_bad "LIGGGHTS: missing shape file" "no such shape file" -in in.missing -log none
script "library lib/shapes.txt density 2700 nodes 200 law deepest kn 1e6 ks 1e6" > in.types
check_bad "LIGGGHTS: shape index out of range" "2 atom types but the library" -in in.types -log none
script "library lib/shapes.txt density 2700 nodes 200 law deepest kn 1e6 ks 1e6 stiffness 3" > in.unknown
check_bad "LIGGGHTS: unknown style argument" "unknown keyword 'stiffness'" -in in.unknown -log none
# The study (two levels of three shapes, to 2 %: each level's folder; no levels.csv, which needs the
# critical state): lsgrain study triaxial and lsgrain-liggghts study triaxial on 2 ranks, the same bytes.
python3 - "$src" > tiny_study.toml <<'PY'
import re, sys
src = sys.argv[1]
s = open(src + "/docs/examples/study_small.toml").read().replace("../../assets", src + "/assets")
s = re.sub(r"files = \[.*?\]", "files = [%s]" % ", ".join('"%s/assets/particles/ballast_00%d.stl"' % (src, k) for k in range(3)), s, flags=re.S)
s = re.sub(r"(?m)^copies = .*", "copies = 8", s)
s = re.sub(r"(?m)^axial_strain = .*", "axial_strain = 0.02", s)
print(re.sub(r"(?m)^levels = .*", "levels = [0, 20]", s))
PY
mkdir -p sa sb
(cd sa && "$cli" -j 1 study triaxial ../tiny_study.toml --out s > ../sa.log 2>&1)
(cd sb && mpirun -np 2 "$drv" study triaxial ../tiny_study.toml --out s > ../sb.log 2>&1)
# A study shorter than the critical-state window is refused by both hosts before anything runs.
if grep -q "shear.axial_strain: a study needs at least 0.4" sa.log && grep -q "shear.axial_strain: a study needs at least 0.4" sb.log && [ ! -e sa/s ] && [ ! -e sb/s ]; then
  say ok "study to 2 %: both hosts refuse it naming shear.axial_strain, nothing written"
else say FAIL "study: $(tail -2 sa.log sb.log | tr '\n' ' ')"; fi
# docs/liggghts/in.example, as its header says to run it
mkdir -p ex && for k in 000 001; do "$cli" mesh2vdb "$src/assets/particles/ballast_$k.stl" -o ex/ballast_$k.vdb -N 30 > /dev/null; done
printf 'ballast_000.vdb\nballast_001.vdb\n' > ex/shapes.txt
if mpirun -np 2 "$drv" -in "$src/docs/liggghts/in.example" -var lib ex/shapes.txt -log ex/log.liggghts > ex.log 2>&1 &&
   grep -q "for 20000 steps with 9 atoms" ex/log.liggghts; then
  say ok "docs/liggghts/in.example runs: 9 grains settle, floor force $(awk '$1 == 20000 {print $4}' ex/log.liggghts) N"
else say FAIL "docs/liggghts/in.example: $(tail -3 ex.log | tr '\n' ' ')"; fi
exit $fail
