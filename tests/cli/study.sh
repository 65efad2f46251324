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
# The per-vertex curvature as the tools read it: MeshLab reads only the PLY's
# quality and colours, ParaView only the .vtp's point arrays.
ply=$out/meshes/ballast_000_A10.0.ply; vtp=$out/meshes/ballast_000_A10.0.vtp
[ -s "$vtp" ] || fail "missing ${vtp#$out/}"
if command -v meshlabserver >/dev/null && command -v xvfb-run >/dev/null; then
  (cd "$work" && xvfb-run -a meshlabserver -i "$ply" -o "$work/resaved.ply" -m vq vc >"$work/ml.log" 2>&1) || fail "meshlabserver: $(tail -3 "$work/ml.log")"
  /usr/bin/python3 - "$ply" "$work/resaved.ply" "$src/scripts" <<'PY' || fail "MeshLab's quality differs from ours"
import sys
import numpy as np
sys.path.insert(0, sys.argv[3])
import ply_scalar
p, curv = ply_scalar.read(sys.argv[1], "curvature")
_, mine = ply_scalar.read(sys.argv[1], "quality")
q, theirs = ply_scalar.read(sys.argv[2], "quality")
_, red = ply_scalar.read(sys.argv[2], "red")
# MeshLab keeps the vertex order of a PLY it opens and saves (no cleaning filter ran).
assert len(theirs) == len(curv) and np.allclose(p, q, atol=1e-6), "vertices differ"
assert np.array_equal(mine, np.where(np.isfinite(curv), curv, 0).astype(np.float32)), "our quality is not the curvature"
assert np.array_equal(theirs, mine), "MeshLab read another quality"
assert np.ptp(theirs) > 0 and np.ptp(red) > 0, "quality or colours are constant: MeshLab shows nothing"
print(f"MeshLab: {len(theirs)} vertices, quality {theirs.min():.4g} .. {theirs.max():.4g} 1/m (ours), red {red.min():.0f} .. {red.max():.0f}")
PY
else
  echo "note: meshlabserver or xvfb-run absent, the PLY's quality not checked in MeshLab"
fi
if command -v pvpython >/dev/null; then  # ParaView itself: its reader, its arrays and ranges
  pvpython --force-offscreen-rendering - "$vtp" "$ply" "$src/scripts" <<'PY' >"$work/pv.log" 2>&1 || fail "ParaView: $(tail -3 "$work/pv.log")"
import sys
sys.path.insert(0, sys.argv[3])
import numpy as np
import ply_scalar
from paraview.simple import XMLPolyDataReader
r = XMLPolyDataReader(FileName=[sys.argv[1]])
r.UpdatePipeline()
names = list(r.PointData.keys())
assert {"curvature_1_per_m", "r_a_m"} <= set(names), names
_, curv = ply_scalar.read(sys.argv[2], "curvature")
lo, hi = r.PointData["curvature_1_per_m"].GetRange()
fin = curv[np.isfinite(curv)]
assert abs(lo - fin.min()) <= 1e-6 * abs(fin.min()) and abs(hi - fin.max()) <= 1e-6 * abs(fin.max()), (lo, hi, fin.min(), fin.max())
print(f"pvpython: arrays {names}, curvature_1_per_m {lo:.4g} .. {hi:.4g}, r_a_m {r.PointData['r_a_m'].GetRange()}")
PY
  cat "$work/pv.log"
fi
vtk_python=""
if /usr/bin/python3 -c "import vtkmodules.vtkIOXML" 2>/dev/null; then vtk_python=/usr/bin/python3
elif command -v pvpython >/dev/null; then vtk_python=pvpython
fi
if [ -n "$vtk_python" ]; then
  "$vtk_python" - "$vtp" "$ply" "$src/scripts" <<'PY' || fail "the .vtp's point arrays are wrong ($vtk_python)"
import sys
sys.path.insert(0, sys.argv[3])
import numpy as np
import ply_scalar
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1])
r.Update()
d = r.GetOutput()
pd = d.GetPointData()
names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
assert {"curvature_1_per_m", "r_a_m"} <= set(names), names
_, curv = ply_scalar.read(sys.argv[2], "curvature")
assert d.GetNumberOfPoints() == len(curv) and d.GetNumberOfCells() > 0
k = vtk_to_numpy(pd.GetArray("curvature_1_per_m"))
ra = vtk_to_numpy(pd.GetArray("r_a_m"))
fin = np.isfinite(curv)
assert np.allclose(k[fin], curv[fin], rtol=1e-6) and np.all(np.isnan(k[~fin])), "curvature differs from the PLY's"
lo, hi = pd.GetArray("curvature_1_per_m").GetRange()
assert hi > lo and np.isfinite(lo) and np.isfinite(hi), (lo, hi)
assert not np.isinf(ra).any() and np.allclose(ra[np.isfinite(ra)], 1 / k[np.isfinite(ra)], rtol=1e-9)
print(f"{sys.executable.split('/')[-1]}: arrays {names}, curvature_1_per_m {lo:.4g} .. {hi:.4g}, r_a_m {np.nanmin(ra):.4g} .. {np.nanmax(ra):.4g}")
PY
else
  echo "note: neither pvpython nor VTK's Python (python3-vtk9) installed, the .vtp not checked"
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
