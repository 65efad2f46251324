#!/usr/bin/env bash
# CLI error handling: bad inputs and options give one line on stderr naming the file and the
# problem, a non-zero exit, and no output (no temporary left behind either).
# usage: errors.sh LSGRAIN WORKDIR
set -u
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work/out"
py=$(command -v python3) || { echo "SKIP: python3 is needed to write the bad inputs"; exit 77; }
"$bin" generate --out "$work/good" --count 1 --seed 3 2>/dev/null || { echo "FAIL: generate"; exit 1; }
good="$work/good/ballast_000.stl"
"$py" "$(dirname "$0")/make_bad_meshes.py" "$good" "$work/bad" || exit 1
pass=0; fail=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }

# expect_error NAME PATTERN ARGS...: non-zero exit, exactly one stderr line, matching PATTERN,
# and the output folder still empty.
expect_error() {
  local name=$1 pattern=$2; shift 2
  "$bin" "$@" >"$work/stdout" 2>"$work/stderr"; local rc=$?
  local lines; lines=$(grep -vc '^lsgrain: warning' "$work/stderr")
  if [ $rc -eq 0 ]; then bad "$name: exit 0"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines error lines: $(cat "$work/stderr")"; return; fi
  if ! grep -qE -- "$pattern" "$work/stderr"; then bad "$name: message '$(cat "$work/stderr")' lacks /$pattern/"; return; fi
  if [ -n "$(ls -A "$work/out")" ]; then bad "$name: left files: $(ls -A "$work/out")"; rm -f "$work/out"/* "$work/out"/.*tmp* 2>/dev/null; return; fi
  ok "$name ($(head -c 150 "$work/stderr"))"
}

B=$work/bad
for cmd in mesh2vdb shape; do
  if [ $cmd = mesh2vdb ]; then o=(-o "$work/out/x.vdb"); else o=(--csv "$work/out/x.csv"); fi
  expect_error "$cmd open"     "open.stl: mesh is open: [0-9]+ boundary edges" $cmd "$B/open.stl" "${o[@]}"
  expect_error "$cmd empty"    "empty.stl: file is empty"                      $cmd "$B/empty.stl" "${o[@]}"
  expect_error "$cmd garbage"  "garbage.stl: "                                  $cmd "$B/garbage.stl" "${o[@]}"
  expect_error "$cmd nan"      "nan.stl: .*non-finite"                          $cmd "$B/nan.stl" "${o[@]}"
  expect_error "$cmd flat"     "flat.stl: .*(no volume|zero)"                   $cmd "$B/flat.stl" "${o[@]}"
  expect_error "$cmd huge"     "huge.stl: .*not a particle size"                $cmd "$B/huge.stl" "${o[@]}"
  expect_error "$cmd missing"  "nowhere.stl"                                    $cmd "$B/nowhere.stl" "${o[@]}"
  expect_error "$cmd resolution" "resolution"                                   $cmd "$good" --resolution 0 "${o[@]}"
  expect_error "$cmd units"    "units"                                          $cmd "$good" --units km "${o[@]}"
  expect_error "$cmd density"  "density"                                        $cmd "$good" --density -5 "${o[@]}"
done
# One bad file among good ones: nothing written (all or nothing) unless --skip-bad.
expect_error "shape batch" "open.stl" shape "$good" "$B/open.stl" --csv "$work/out/x.csv"
"$bin" shape "$good" "$B/open.stl" --skip-bad --csv "$work/out/skip.csv" 2>"$work/stderr"
if [ $? -eq 0 ] && [ "$(wc -l <"$work/out/skip.csv")" -eq 2 ] && grep -q "skipped.*open.stl" "$work/stderr"; then ok "shape --skip-bad"; else bad "shape --skip-bad"; fi
rm -f "$work/out"/*
expect_error "vdb2mesh not-vdb" "garbage.stl: not a VDB file" vdb2mesh "$B/garbage.stl" -o "$work/out/x.stl"
"$bin" mesh2vdb "$good" -o "$work/good.vdb" 2>/dev/null || bad "mesh2vdb good"
head -c 2000 "$work/good.vdb" > "$work/truncated.vdb"
expect_error "vdb2mesh truncated" "truncated.vdb: corrupt or truncated VDB file" vdb2mesh "$work/truncated.vdb" -o "$work/out/x.stl"
expect_error "vdb2mesh grid" "no level-set grid named 'nope'" vdb2mesh "$work/good.vdb" --grid nope -o "$work/out/x.stl"
expect_error "vdb2mesh format" "unknown mesh format" vdb2mesh "$work/good.vdb" -o "$work/out/x.xyz"
expect_error "vdb2mesh iso" "good.vdb: --iso: grid .*iso-value 1 m lies outside its narrow band" vdb2mesh "$work/good.vdb" --iso 1 -o "$work/out/x.stl"

# Inside-out input: same numbers as the original, with a warning.
"$py" - "$good" "$work/flipped.stl" <<'PY'
import struct, sys
d = open(sys.argv[1], "rb").read(); n = struct.unpack_from("<I", d, 80)[0]
out = bytearray(d[:84])
for i in range(n):
    t = d[84 + 50 * i: 84 + 50 * (i + 1)]
    out += t[:12] + t[12:24] + t[36:48] + t[24:36] + t[48:50]
open(sys.argv[2], "wb").write(out)
PY
"$bin" shape "$good" 2>/dev/null | tail -n 1 | cut -d, -f3- > "$work/a.csv"
"$bin" shape "$work/flipped.stl" 2>"$work/stderr" | tail -n 1 | cut -d, -f3- > "$work/b.csv"
if cmp -s "$work/a.csv" "$work/b.csv" && grep -q "inside-out" "$work/stderr"; then ok "inside-out flipped with a warning, same results"; else bad "inside-out"; fi

# abrade: bad levels and sizes are refused before any work; nothing is written.
expect_error "abrade level 0"      "outside \\(0, 100\\)"  abrade "$good" --out "$work/out" --levels 0,5
expect_error "abrade level 100"    "outside \\(0, 100\\)"  abrade "$good" --out "$work/out" --levels 5,100
expect_error "abrade unsorted"     "increase strictly"     abrade "$good" --out "$work/out" --levels 10,5
expect_error "abrade duplicated"   "increase strictly"     abrade "$good" --out "$work/out" --levels 5,5
expect_error "abrade too small"    "ballast_000.stl: particle too small for the voxel size" abrade "$good" --out "$work/out" --voxel-size 0.01
expect_error "abrade coarse"       "too coarse for abrasion" abrade "$good" --out "$work/out" --resolution 12
expect_error "abrade cfl"          "CFL"                   abrade "$good" --out "$work/out" --cfl 2
expect_error "abrade open"         "open.stl: mesh is open" abrade "$B/open.stl" --out "$work/out"
# Interrupt mid-run: exit 130, one error line, no output file (not even a staging folder).
"$bin" abrade "$good" --out "$work/out" --levels 10,20,30 --resolution 150 >"$work/stdout" 2>"$work/stderr" &  # ~1 min of work
pid=$!; sleep 2; kill -INT $pid; wait $pid; rc=$?
if [ $rc -eq 130 ] && grep -q "interrupted" "$work/stderr" && [ -z "$(ls -A "$work/out")" ]; then ok "abrade interrupted: exit 130, nothing written"
else bad "abrade interrupt: rc=$rc, $(cat "$work/stderr"), files: $(ls -A "$work/out")"; fi

# Triaxial configs: one line naming the file and key, nothing written (the run folder is $work/out/run).
T=$work/tx; mkdir -p "$T/empty"
printf 'not a vdb' > "$T/broken.vdb"
lib="[shapes]\nfiles = [\"$good\"]\n"
printf "$lib[shear]\nstrain_rat = 0.01\n" > "$T/unknown.toml"
printf "$lib[contact]\nkn = -4e6\n" > "$T/negative.toml"
printf "[shapes]\nfiles = []\n" > "$T/nolib.toml"
printf "[shapes]\nfiles = [\"empty\"]\n" > "$T/emptydir.toml"
printf "[shapes]\nfiles = [\"broken.vdb\"]\n" > "$T/broken.toml"
printf "$lib[output\n" > "$T/syntax.toml"
expect_error "triaxial unknown key"  "unknown.toml: shear.strain_rat: unknown key"      triaxial "$T/unknown.toml" --out "$work/out/run"
expect_error "triaxial negative kn"  "negative.toml: contact.kn: must lie in"           triaxial "$T/negative.toml" --out "$work/out/run"
expect_error "triaxial no shapes"    "nolib.toml: shapes.files: the shape library is empty" triaxial "$T/nolib.toml" --out "$work/out/run"
expect_error "triaxial empty folder" "emptydir.toml: shapes.files: .*holds no mesh"     triaxial "$T/emptydir.toml" --out "$work/out/run"
expect_error "triaxial broken vdb"   "broken.vdb"                                       triaxial "$T/broken.toml" --out "$work/out/run"
expect_error "triaxial syntax"       "syntax.toml:[0-9]+: "                             triaxial "$T/syntax.toml" --out "$work/out/run"
expect_error "triaxial missing"      "nowhere.toml: no such file"                       triaxial "$T/nowhere.toml" --out "$work/out/run"
printf "$lib" > "$T/good.toml"
expect_error "triaxial resume"       "no checkpoint to resume from"                     triaxial "$T/good.toml" --out "$work/out/run" --resume

# analyze: a run folder whose contact snapshot is truncated, of another version, or missing.
R=$work/run_bad; mkdir -p "$R/contacts"
"$py" - "$R/contacts" <<'PY'
import struct, sys
d = sys.argv[1]
head = b"lsgcontc" + struct.pack("<4i2q5d", 1, 1, 2, 0, 100, 3, 0.5, 0.4, 0.1, 0.1, 0.1)
rec = struct.pack("<3i", 0, 1, 0) + struct.pack("<21d", *([0.0] * 21))
open(d + "/contacts_0000000100.bin", "wb").write(head + rec * 2)  # 3 promised, 2 there
open(d + "/../version.bin", "wb").write(b"lsgcontc" + struct.pack("<4i2q5d", 9, 1, 2, 0, 100, 0, 0.5, 0.4, 0.1, 0.1, 0.1))
PY
expect_error "analyze truncated"     "contacts_0000000100.bin: truncated"               analyze "$R" --out "$work/out/an"
mv "$R/version.bin" "$R/contacts/contacts_0000000100.bin"
expect_error "analyze version"       "contacts_0000000100.bin: contact snapshot format version 9" analyze "$R" --out "$work/out/an"
expect_error "analyze no run"        "no contacts/ folder"                              analyze "$work/nowhere" --out "$work/out/an"

# Option and exit-code errors. Exit codes: a bad option is 1 (CLI11's own codes were 104-114).
for args in "shape" "shape $good --bogus" "abrade $good" "mesh2vdb $good" "vdb2mesh" "--threads x shape $good" "nosuchcommand"; do
  # shellcheck disable=SC2086
  "$bin" $args >/dev/null 2>"$work/stderr"; rc=$?
  if [ $rc -eq 1 ] && [ "$(wc -l <"$work/stderr")" -eq 1 ]; then ok "parse error exit 1: $args"; else bad "parse error '$args': rc=$rc $(cat "$work/stderr")"; fi
done
"$bin" --help >/dev/null 2>&1 && "$bin" shape --help >/dev/null 2>&1 && "$bin" --version >/dev/null 2>&1 && ok "--help/--version exit 0" || bad "--help/--version"
# Level names unique at the printed precision, strict lists, positive voxel sizes.
expect_error "abrade levels 5,5.01"  "both named A05.0"          abrade "$good" --out "$work/out" --levels 5,5.01
expect_error "abrade level 0.01"     "like the fresh particle"   abrade "$good" --out "$work/out" --levels 0.01
expect_error "abrade levels 5,,10"   "--levels .*'' is not a number" abrade "$good" --out "$work/out" --levels 5,,10
expect_error "abrade levels 5%"      "'5%' is not a number"      abrade "$good" --out "$work/out" --levels 5%
expect_error "abrade voxel 0"        "--voxel-size: voxel size 0 m" abrade "$good" --out "$work/out" --voxel-size 0
expect_error "study levels 5,,10"    "is not a number"           study shapes "$good" --out "$work/out" --levels 5,,10
for f in -1 2 nan; do
  expect_error "shape stray $f"      "stray-shell fraction"      shape "$good" --stray-shell-fraction $f --csv "$work/out/x.csv"
done
# Voxels below OpenVDB's smallest scale: a clear error, not an internal one (exit 2).
expect_error "shape tiny (m read as mm)" "ballast_000.stl.*voxel size .* below the smallest" shape "$good" --units mm --csv "$work/out/x.csv"
# Outputs that would overwrite an input, or whose name says another format.
cp "$good" "$work/in.stl"
expect_error "shape --csv INPUT"     "in.stl: --csv writes CSV"  shape "$work/in.stl" --csv "$work/in.stl"
expect_error "mesh2vdb -o INPUT"     "in.stl: is an input file"  mesh2vdb "$work/in.stl" -o "$work/in.stl"
expect_error "asperity -o x.stl"     "x.stl: asperity writes PLY" asperity "$good" -o "$work/out/x.stl"
cmp -s "$good" "$work/in.stl" && ok "input left intact" || bad "input overwritten"
# A bad --json must not leave the --csv behind (outputs are checked before any work).
expect_error "shape bad --json"      "nodir/x.json: folder .* does not exist" shape "$good" --csv "$work/out/x.csv" --json "$work/nodir/x.json"
# --out that is a file: one line naming it, exit 1 (was "internal error", exit 2).
: > "$work/afile"
expect_error "abrade new --out removed" "open.stl: mesh is open" abrade "$B/open.stl" --out "$work/out/new/deeper"
expect_error "abrade --out FILE"     "afile: exists and is not a folder" abrade "$good" --out "$work/afile"
expect_error "study --out FILE"      "afile: exists and is not a folder" study shapes "$good" --out "$work/afile"
expect_error "study --out under FILE" "afile/x: .*afile is not a folder" study shapes "$good" --out "$work/afile/x"
# A directory given as a mesh, a mesh too small for APSS: the file is named.
expect_error "shape directory"       "bad: is a folder"           shape "$B" --csv "$work/out/x.csv"
expect_error "asperity few vertices" "tetra.stl: mesh has 4 vertices, APSS needs at least" asperity "$B/tetra.stl" -o "$work/out/x.ply"
# Batches: one bad input among good ones writes nothing; --skip-bad writes the good ones.
expect_error "abrade batch"          "open.stl: mesh is open"     abrade "$good" "$B/open.stl" --out "$work/out" --levels 5
"$bin" abrade "$good" "$B/open.stl" --out "$work/out/skip" --levels 5 --skip-bad 2>"$work/stderr"; rc=$?
if [ $rc -eq 0 ] && grep -q "skipped.*open.stl" "$work/stderr" && [ -f "$work/out/skip/ballast_000.vdb" ] && [ ! -e "$work/out/skip/open.vdb" ] \
   && [ "$(grep -c ballast_000 "$work/out/skip/abrasion.csv")" -eq 2 ] && [ -z "$(ls -A "$work/out/skip" | grep '^\.')" ]; then ok "abrade --skip-bad"
else bad "abrade --skip-bad: rc=$rc $(cat "$work/stderr"); $(ls -A "$work/out/skip")"; fi
rm -rf "$work/out"/* "$work/out"/.[!.]*
# VDB files that are not usable level sets (written with pyopenvdb where present).
if /usr/bin/python3 -c "import pyopenvdb" 2>/dev/null; then
  /usr/bin/python3 - "$work/good.vdb" "$work" <<'PY'
import sys, math, pyopenvdb as vdb
g = vdb.readAll(sys.argv[1])[0][0]
def save(name, grid): vdb.write(sys.argv[2] + "/" + name, grids=[grid])
n = g.deepCopy(); acc = n.getAccessor(); ijk = next(n.iterOnValues())["min"]
acc.setValueOn(ijk, float("nan")); save("nan.vdb", n)
f = g.deepCopy(); f.mapAll(lambda v: -v); f.background = -g.background; save("flipped.vdb", f)
k = g.deepCopy(); k.transform = vdb.createLinearTransform(voxelSize=1000.0); save("km.vdb", k)
PY
  expect_error "vdb2mesh NaN"     "nan.vdb: grid .*non-finite"          vdb2mesh "$work/nan.vdb" -o "$work/out/x.stl"
  expect_error "vdb2mesh flipped" "flipped.vdb: grid .*inside-out"      vdb2mesh "$work/flipped.vdb" -o "$work/out/x.stl"
  expect_error "vdb2mesh 1 km"    "km.vdb: grid .*voxel size 1000 m"    vdb2mesh "$work/km.vdb" -o "$work/out/x.stl"
  # OpenVDB's own sphere with its default band (3 voxels), as Houdini or Blender write one: widened.
  /usr/bin/python3 -c "import pyopenvdb as vdb, sys; g = vdb.createLevelSetSphere(radius=0.02, voxelSize=0.0016, halfWidth=3.0); g.name = 'ball'; vdb.write(sys.argv[1], grids=[g])" "$work/ovdb_sphere.vdb"
  "$bin" abrade "$work/ovdb_sphere.vdb" --out "$work/out/ovdb" --levels 5 >"$work/stdout" 2>"$work/stderr"; rc=$?
  if [ $rc -eq 0 ] && [ "$(grep -c "grid 'ball': narrow band of 3 voxels widened to 5" "$work/stderr")" -eq 1 ] && [ -f "$work/out/ovdb/ovdb_sphere.vdb" ]; then
    ok "abrade pyopenvdb's createLevelSetSphere (half-width 3): one warning, written"
  else bad "abrade pyopenvdb sphere: rc=$rc $(cat "$work/stderr")"; fi
  rm -rf "$work/out"/* "$work/out"/.[!.]*
else echo "skip: pyopenvdb absent, VDB content checks not run through a second writer"; fi

# Inputs that are not regular files are refused before anything opens them: a FIFO would block
# open() deaf to Ctrl-C (run under timeout: a regression fails instead of hanging the suite).
mkfifo "$work/pipe.stl" "$work/pipe.vdb" "$work/pipe.toml"
mkdir -p "$work/folder.vdb"
# expect_error_in SECONDS NAME PATTERN ARGS...: expect_error with the command under timeout.
expect_error_in() {
  local t=$1 name=$2 pattern=$3; shift 3
  timeout -s KILL "$t" "$bin" "$@" >"$work/stdout" 2>"$work/stderr"; local rc=$?
  if [ $rc -eq 137 ]; then bad "$name: still running after $t s (killed)"; return; fi
  if [ $rc -eq 0 ]; then bad "$name: exit 0"; return; fi
  if [ "$(grep -vc '^lsgrain: warning' "$work/stderr")" -ne 1 ]; then bad "$name: $(cat "$work/stderr")"; return; fi
  if ! grep -qE -- "$pattern" "$work/stderr"; then bad "$name: message '$(cat "$work/stderr")' lacks /$pattern/"; return; fi
  if [ -n "$(ls -A "$work/out")" ]; then bad "$name: left files: $(ls -A "$work/out")"; rm -rf "$work/out"/* "$work/out"/.[!.]*; return; fi
  ok "$name ($(head -c 150 "$work/stderr"))"
}
expect_error_in 20 "shape FIFO"      "pipe.stl: is a FIFO"  shape "$work/pipe.stl" --csv "$work/out/x.csv"
expect_error_in 20 "mesh2vdb FIFO"   "pipe.stl: is a FIFO"  mesh2vdb "$work/pipe.stl" -o "$work/out/x.vdb"
expect_error_in 20 "abrade FIFO"     "pipe.stl: is a FIFO"  abrade "$work/pipe.stl" --out "$work/out"
expect_error_in 20 "abrade FIFO .vdb" "pipe.vdb: is a FIFO" abrade "$work/pipe.vdb" --out "$work/out"
expect_error_in 20 "triaxial FIFO config" "pipe.toml: is a FIFO" triaxial "$work/pipe.toml" --out "$work/out/run"
expect_error_in 20 "vdb2mesh FIFO"   "pipe.vdb: is a FIFO"  vdb2mesh "$work/pipe.vdb" -o "$work/out/x.stl"
expect_error_in 20 "vdb2mesh folder .vdb" "folder.vdb: is a folder" vdb2mesh "$work/folder.vdb" -o "$work/out/x.stl"
expect_error_in 20 "vdb2mesh /dev/urandom" "/dev/urandom: is a device" vdb2mesh /dev/urandom -o "$work/out/x.stl"
expect_error_in 20 "shape /dev/urandom" "/dev/urandom: is a device" shape /dev/urandom --csv "$work/out/x.csv"
printf '# only comments\n# no vertices\n' > "$work/comments.obj"
expect_error "shape OBJ of comments" "comments.obj: file holds no faces" shape "$work/comments.obj" --csv "$work/out/x.csv"

# A level set with OpenVDB's default band (3 voxels) is widened for the flow, with one warning.
"$bin" mesh2vdb "$good" --half-width 3 -o "$work/thin.vdb" 2>/dev/null || bad "mesh2vdb --half-width 3"
"$bin" abrade "$work/thin.vdb" --out "$work/out/thin" --levels 5 >"$work/stdout" 2>"$work/stderr"; rc=$?
if [ $rc -eq 0 ] && [ "$(grep -c 'widened to 5 voxels' "$work/stderr")" -eq 1 ] && [ "$(grep -c 'warning' "$work/stderr")" -eq 1 ] \
   && [ -f "$work/out/thin/thin.vdb" ]; then ok "abrade a 3-voxel band: one warning, written"
else bad "abrade a 3-voxel band: rc=$rc $(cat "$work/stderr")"; fi
rm -rf "$work/out"/* "$work/out"/.[!.]*

# generate: the prefix names files inside --out; sizes are particle sizes.
expect_error "generate --prefix ../x" "--prefix '../x': a file-name prefix, not a path" generate --out "$work/out/g" --count 1 --prefix ../x
expect_error "generate --prefix a/b"  "--prefix 'a/b': a file-name prefix, not a path"  generate --out "$work/out/g" --count 1 --prefix a/b
expect_error "generate --d-max 1e12"  "not particle sizes"                              generate --out "$work/out/g" --count 1 --d-max 1e12
# Number lists are plain decimals.
expect_error "abrade levels 0x5"      "'0x5' is not a number"    abrade "$good" --out "$work/out" --levels 0x5
# Output names say the format written.
expect_error "shape --json x.csv"     "x.csv: --json writes JSON" shape "$good" --json "$work/out/x.csv"
expect_error "shape --csv x.json"     "x.json: --csv writes CSV"  shape "$good" --csv "$work/out/x.json"
# An unknown subcommand is named.
expect_error "unknown subcommand"     "frob"                     frob
for n in -1 0 100000; do
  expect_error "bench shape --bench-threads $n" "bench-threads" bench shape "$good" --bench-threads $n
done
# bench abrade checks its --out before the work (nothing printed to stdout first).
expect_error "bench abrade --out FILE/x.vdb" "afile/x.vdb: folder .* does not exist" bench abrade --out "$work/afile/x.vdb"
[ -s "$work/stdout" ] && bad "bench abrade printed before failing: $(head -c 200 "$work/stdout")" || ok "bench abrade: nothing printed before the error"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
