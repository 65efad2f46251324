#!/usr/bin/env bash
# lsgrain study shapes end to end on two bundled particles (coarse, one level): tables, meshes,
# figures and report from scripts/plot_study.py; bad inputs give one-line errors and no output.
# usage: study.sh LSGRAIN_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
out=$work/study
"$bin" study shapes "$src/assets/particles/ballast_000.stl" "$src/assets/particles/ballast_001.stl" \
  --out "$out" -N 30 --levels 10 --grading "$src/docs/examples/grading_en13450_a.csv" 2>"$work/log" || fail "study run: $(cat "$work/log")"
for f in study.csv study.json ra_histograms.csv psd.csv settings.json grading.csv meshes/ballast_000_A00.0.ply meshes/ballast_001_A10.0.ply; do
  [ -s "$out/$f" ] || fail "missing $f"
done
[ "$(wc -l < "$out/study.csv")" -eq 5 ] || fail "study.csv should have 4 rows (2 particles x 2 levels)"
head -1 "$out/study.csv" | grep -q "concave_fraction,r_a_convex_p10_m" || fail "study.csv header lacks the r_a columns"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$src/scripts/plot_study.py" "$out" >/dev/null || fail "plot_study.py"
  for f in fig1a_psd.png fig1b_zingg.png fig4_cdfs.png fig6_ra.png ra/ballast_000.png report.md; do [ -s "$out/$f" ] || fail "missing $f"; done
  grep -q "concave fraction" "$out/report.md" || fail "report lacks the concave fraction"
else
  echo "note: python3-matplotlib absent, figures not checked"
fi
# Bad inputs: a one-line error naming the problem, non-zero exit, nothing written.
printf 'sieve_mm,lower_pct,upper_pct\n22.4,5,3\n' > "$work/bad_grading.csv"
if "$bin" study shapes "$src/assets/particles/ballast_000.stl" --out "$work/bad1" --grading "$work/bad_grading.csv" 2>"$work/err"; then fail "bad grading accepted"; fi
grep -q "bad_grading.csv: line 2" "$work/err" || fail "grading error does not name file and line: $(cat "$work/err")"
[ "$(wc -l < "$work/err")" -eq 1 ] || fail "grading error is not one line"
[ ! -e "$work/bad1" ] || fail "output written despite the bad grading file"
if "$bin" study shapes "$work/nothing_here.stl" --out "$work/bad2" 2>"$work/err"; then fail "missing input accepted"; fi
grep -q "nothing_here.stl" "$work/err" || fail "missing input not named"
[ ! -e "$work/bad2/study.csv" ] || fail "output written for a missing input"
mkdir -p "$work/empty"
if "$bin" study shapes "$work/empty" --out "$work/bad3" 2>"$work/err"; then fail "empty folder accepted"; fi
grep -q "holds no mesh" "$work/err" || fail "empty folder not reported"
echo "study CLI: ok"
