#!/usr/bin/env bash
# scripts/make_shape_set.py on the shared real stones (../shared/data/scans/stonepacking-3d, cm):
# the set's percent passing by mass meets the grading's band middles within 1 % at every sieve,
# every scale is target / I (recomputed here), the stones keep their order of size, and the paths
# resolve from the set's folder (tests/test_shape_set.cpp reads sets into runs). A missing stone and a
# bad grading: one line, exit 1, nothing written. Exit 77 where ../shared is absent.
# usage: make_shape_set.sh LSGRAIN_BINARY SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1; src=$2; work=$3
py=/usr/bin/python3
stones=$src/../shared/data/scans/stonepacking-3d/stones
fail() { echo "FAIL: $*"; exit 1; }
if [ ! -d "$stones" ]; then echo "skip: $stones absent (the shared real stones): shape sets not checked"; exit 77; fi
rm -rf "$work"; mkdir -p "$work"
"$py" "$src/scripts/make_shape_set.py" "$stones" --units cm --grading "$src/docs/examples/grading_en13450_a.csv" --out "$work/set.csv" \
  --lsgrain "$bin" > "$work/log" 2>&1 || fail "make_shape_set.py: $(cat "$work/log")"
"$py" - "$work/set.csv" "$src/docs/examples/grading_en13450_a.csv" <<'EOF' || exit 1
import csv, sys
s, g = sys.argv[1:3]
rows = [r for r in csv.DictReader(l for l in open(s) if not l.startswith("#"))]
band = [(float(r["sieve_mm"]) * 1e-3, (float(r["lower_pct"]) + float(r["upper_pct"])) / 2) for r in csv.DictReader(open(g))]
errors = []
if len(rows) != 99:
    errors.append("%d stones, not 99" % len(rows))
total = sum(float(r["volume_m3"]) for r in rows)
for d, p in band[1:]:  # the smallest sieve: no mass below it by construction
    got = 100 * sum(float(r["volume_m3"]) for r in rows if float(r["target_I_m"]) <= d) / total
    if abs(got - p) > 1.0:
        errors.append("%.1f mm: %.1f %% passing, band middle %.1f %%" % (1e3 * d, got, p))
for r in rows:
    if abs(float(r["scale"]) * float(r["I_m"]) / float(r["target_I_m"]) - 1) > 1e-5:  # I_m and target printed to 6 digits
        errors.append("%s: scale %s x I %s != target %s" % (r["file"], r["scale"], r["I_m"], r["target_I_m"]))
by_i = sorted(rows, key=lambda r: float(r["I_m"]))
if [float(r["target_I_m"]) for r in by_i] != sorted(float(r["target_I_m"]) for r in by_i):
    errors.append("the stones do not keep their order of size")
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors)); sys.exit(1)
print("ok   99 stones scaled; passing within 1 % of the band middles")
EOF
first=$(awk -F, 'NR == 3 {print $1}' "$work/set.csv")
[ -f "$work/$first" ] || fail "the set's relative path $first does not resolve from $work"
# Bad input: a missing stone, a grading without its columns.
"$py" "$src/scripts/make_shape_set.py" "$stones/stone_000.obj" "$work/nope.obj" --units cm --grading "$src/docs/examples/grading_en13450_a.csv" \
  --out "$work/bad.csv" --lsgrain "$bin" > /dev/null 2> "$work/err"; rc=$?
[ $rc -ne 0 ] && [ "$(wc -l < "$work/err")" -eq 1 ] && grep -q "nope.obj: no such stone" "$work/err" && [ ! -e "$work/bad.csv" ] \
  || fail "a missing stone: rc $rc, $(cat "$work/err")"
printf 'size,passing\n40,50\n' > "$work/g.csv"
"$py" "$src/scripts/make_shape_set.py" "$stones/stone_000.obj" --units cm --grading "$work/g.csv" --out "$work/bad.csv" --lsgrain "$bin" \
  > /dev/null 2> "$work/err"; rc=$?
[ $rc -ne 0 ] && grep -q "g.csv" "$work/err" && [ ! -e "$work/bad.csv" ] || fail "a bad grading: rc $rc, $(cat "$work/err")"
echo "ok   a missing stone and a bad grading refused in one line"
