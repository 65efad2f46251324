#!/usr/bin/env bash
# A full disk, for every writer of the CLI and the Python module: each command writes into a small
# tmpfs filled up to FREE bytes and must exit non-zero with ONE line naming the folder and "No space
# left on device"; afterwards every file there is complete (byte-equal to what the same command
# writes with room: a control run that must succeed) and a file that was there before is unchanged.
# usage: disk_full.sh LSGRAIN PYTHON PYTHONPATH WORKDIR   (PYTHON "-": no Python cases)
# Mounting: root mounts in a private mount namespace (unshare -m), others in a user namespace
# (unshare -rm); where neither works the test skips (exit 77).
set -u
bin=$1; py=$2; pypath=$3; work=$4
if [ -z "${LSGRAIN_DISK_FULL_NS:-}" ]; then
  export LSGRAIN_DISK_FULL_NS=1
  if [ "$(id -u)" -eq 0 ] && unshare -m --propagation private true 2>/dev/null; then
    exec unshare -m --propagation private bash "$0" "$@"
  elif [ "$(id -u)" -ne 0 ] && unshare -rm true 2>/dev/null; then
    exec unshare -rm bash "$0" "$@"
  elif [ "$(id -u)" -ne 0 ]; then
    echo "SKIP: a small tmpfs needs root or user namespaces (unshare -rm)"; exit 77
  fi  # root without unshare: a plain mount, unmounted on exit
fi
F=$work/full
umount "$F" 2>/dev/null
rm -rf "$work"; mkdir -p "$work/in" "$work/ref" "$F"
mount -t tmpfs -o size=4m tmpfs "$F" || { echo "SKIP: cannot mount a tmpfs on $F"; exit 77; }
trap 'umount "$F" 2>/dev/null' EXIT
pass=0; fail=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }

# Inputs (outside the tmpfs): a particle, its level set, a small triaxial run.
I=$work/in
"$bin" generate --out "$I" --count 1 --seed 3 >/dev/null 2>&1 || { echo "FAIL: generate"; exit 1; }
"$bin" mesh2vdb "$I/ballast_000.stl" -o "$I/p.vdb" >/dev/null 2>&1 || { echo "FAIL: mesh2vdb"; exit 1; }
# 8 copies, shear to 0.2 % (~5 s): snapshots (vtk/, contacts/), appended tables and checkpoints.
triaxial_cfg() {
  printf '[shapes]\nfiles = ["%s"]\ncopies = 8\nnodes = 200\nresolution = 20\n[shear]\nstrain_rate = 0.0005\naxial_strain = %s\n[specimen]\nsolid_fraction = 0.04\n[contact]\nmode = "deepest"\nrestitution = 0.5\n[output]\nevery = 100\ncheckpoint_every = 3000\n[integration]\ndensity_scaling = 100.0\n' "$I/ballast_000.stl" "$1" > "$2"
}
triaxial_cfg 0.002 "$I/t.toml"
triaxial_cfg 0.01 "$I/t_long.toml"
"$bin" triaxial "$I/t.toml" --out "$I/run" >/dev/null 2>&1 || { echo "FAIL: the input triaxial run"; exit 1; }
# A run stopped (Ctrl-C) after its first periodic checkpoint, to resume (to 0.2 %: the strain may change).
"$bin" triaxial "$I/t_long.toml" --out "$I/half" >/dev/null 2>&1 &
tx=$!
for _ in $(seq 600); do [ -s "$I/half/checkpoint.bin" ] && break; sleep 0.05; done
kill -INT $tx; wait $tx
[ $? -eq 130 ] || { echo "FAIL: the run to resume was not stopped by Ctrl-C"; exit 1; }

# fill FREE: the tmpfs full but FREE bytes (a multiple of 4096: tmpfs counts pages).
fill() {
  rm -f "$F/zz_filler"
  dd if=/dev/zero of="$F/zz_filler" bs=4096 status=none 2>/dev/null
  [ "$1" -gt 0 ] && truncate -s "-$1" "$F/zz_filler"
  return 0
}

# complete FILE REF: FILE is a whole output: equal to REF; a table appended row by row
# (timeseries.csv, micro.csv) is REF's first rows; a .pvd is closed; summary.json is valid JSON; checkpoint.bin holds the
# bytes its header announces (24 header bytes + payload).
complete() {
  local f=$1 r=$2
  [ -s "$f" ] || { echo "empty"; return; }
  [ -f "$r" ] || { echo "not written by the control run (a temporary left behind?)"; return; }
  case $(basename "$f") in
    timeseries.csv|micro.csv)
      cmp -s -n "$(stat -c %s "$f")" "$f" "$r" && [ -z "$(tail -c 1 "$f")" ] || echo "not whole rows of the control's";;
    *.pvd) [ "$(tail -n 1 "$f")" = "</VTKFile>" ] || echo "not closed";;
    summary.json)  # a run that stopped keeps the summary of where it stood: whole JSON, not the control's
      /usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$f" 2>/dev/null || echo "not valid JSON";;
    checkpoint.bin)
      local n; n=$(od -An -t u8 -j 8 -N 8 "$f" | tr -d ' ')
      [ "$(stat -c %s "$f")" = $((24 + n)) ] || echo "$(stat -c %s "$f") bytes, the header says $((24 + n))";;
    *) cmp -s "$f" "$r" || echo "differs from the control's ($(stat -c %s "$f") bytes, control $(stat -c %s "$r"))";;
  esac
}

# check NAME REFDIR: every file in the tmpfs (but the filler) was there before and is unchanged,
# or is complete against REFDIR.
check() {
  local name=$1 ref=$2 problems="" f rel why
  while IFS= read -r f; do
    rel=${f#"$F"/}
    [ "$rel" = zz_filler ] && continue
    if grep -qxF "$(sha256sum "$f" | cut -d' ' -f1)  $rel" "$work/before"; then continue; fi
    why=$(complete "$f" "$ref/$rel")
    [ -n "$why" ] && problems="$problems $rel: $why;"
  done < <(find "$F" -type f | sort)
  while IFS= read -r line; do  # a file that was there before is still there
    rel=${line#*  }
    [ -f "$F/$rel" ] || problems="$problems $rel: was there before, now gone;"
  done < "$work/before"
  if [ -n "$problems" ]; then bad "$name: files:$problems"; return 1; fi
}

# run_case NAME FREE PREVIOUS CMD...: CMD with @ for its output folder; runs it with @ = a control
# folder (must succeed), then with @ = the tmpfs holding the PREVIOUS files (space-separated paths
# relative to @, "-" for none; or "copy:DIR": a copy of folder DIR as @/NAME-OF-DIR) and FREE bytes free.
run_case() {
  local name=$1 free=$2 prev=$3; shift 3
  local ref=$work/ref/$name a args=()
  mkdir -p "$ref"
  for a in "$@"; do args+=("${a//@/$ref}"); done
  case $prev in copy:*) cp -a "${prev#copy:}" "$ref/";; esac
  if ! "${args[@]}" >"$work/stdout" 2>"$work/stderr"; then bad "$name: the control run failed: $(tail -n 3 "$work/stderr")"; return; fi
  find "$F" -mindepth 1 -maxdepth 1 -exec rm -rf {} +
  case $prev in
    -) ;;
    copy:*) cp -a "${prev#copy:}" "$F/";;
    *) for a in $prev; do mkdir -p "$(dirname "$F/$a")"; echo "previous $a" > "$F/$a"; done;;
  esac
  fill "$free"
  (cd "$F" && find . -type f ! -name zz_filler -printf '%P\n' | sort | while IFS= read -r a; do echo "$(sha256sum "$a" | cut -d' ' -f1)  $a"; done) > "$work/before"
  args=(); for a in "$@"; do args+=("${a//@/$F}"); done
  "${args[@]}" >"$work/stdout" 2>"$work/stderr"; local rc=$?
  local lines; lines=$(grep -vc '^lsgrain: warning\|UserWarning\|warnings.warn' "$work/stderr")
  if [ $rc -eq 0 ]; then bad "$name: exit 0 on a full disk: $(tail -n 2 "$work/stderr" "$work/stdout" | tr '\n' ' ')"; check "$name" "$ref"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines error lines: $(cat "$work/stderr")"; return; fi
  if ! grep -q "$F/.*No space left on device" "$work/stderr"; then bad "$name: message lacks the path and 'No space left on device': $(cat "$work/stderr")"; return; fi
  check "$name" "$ref" && ok "$name (free $free: $(grep -v '^lsgrain: warning' "$work/stderr" | sed "s|$work/||g" | head -c 150))"
}

P=$I/ballast_000.stl
for free in 0 8192; do
  run_case "mesh2vdb free$free" $free "x.vdb" "$bin" mesh2vdb "$P" -o @/x.vdb
done
for ext in stl ply obj; do
  run_case "vdb2mesh $ext" 8192 "x.$ext" "$bin" vdb2mesh "$I/p.vdb" -o "@/x.$ext"
done
run_case "shape csv"      0 "s.csv"        "$bin" shape "$P" --csv @/s.csv
run_case "shape json"     0 "s.json"       "$bin" shape "$P" --json @/s.json
run_case "asperity ply"   8192 "ra.ply"    "$bin" asperity "$P" -o @/ra.ply
# generate: the particles before the one that hit the full disk are whole, that one absent.
run_case "generate"       $((160 * 1024)) "gen/ballast_000.stl" "$bin" generate --out @/gen --count 20 --seed 1
run_case "abrade"         65536 "ab/abrasion.csv" "$bin" abrade "$P" --out @/ab --levels 5 --resolution 20
run_case "analyze (vtp, csv, json)" 8192 "an/summary.json" "$bin" analyze "$I/run" --out @/an
# triaxial: a new run, full at several points (snapshots, tables, checkpoint); then a resume of a
# stopped run, its files there before.
for free in 0 65536 204800 409600; do
  run_case "triaxial free$free" $free - "$bin" triaxial "$I/t.toml" --out @/run
done
for free in 0 204800; do
  run_case "triaxial resume free$free" $free "copy:$I/half" "$bin" triaxial "$I/t.toml" --out @/half --resume
done
if [ "$py" != - ]; then
  pyrun() { PYTHONPATH=$pypath PYTHONDONTWRITEBYTECODE=1 "$py" -c "import sys, lsgrain
try:
    $1
except lsgrain.Error as e:
    print('lsgrain.Error:', e, file=sys.stderr); sys.exit(1)" ; }
  run_case "python write_vdb" 8192 "x.vdb" pyrun "lsgrain.write_vdb('@/x.vdb', lsgrain.read_vdb('$I/p.vdb'))"
  run_case "python abrade_files (meshes)" 65536 "pab/abrasion.csv" pyrun "lsgrain.abrade_files(['$P'], '@/pab', [5.0], resolution=20, mesh_format='ply')"
fi
echo "disk_full: $pass passed, $fail failed"
[ $fail -eq 0 ]
