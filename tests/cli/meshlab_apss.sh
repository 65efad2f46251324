#!/usr/bin/env bash
# Our APSS curvature (lsgrain asperity) against MeshLab's own "Colorize curvature (APSS)"
# (meshlabserver under xvfb-run, every parameter listed in the .mlx) on the shared eesd scans:
# per particle, median curvature within 5 % and concave fraction within 0.03.
# Skips (exit 77) with a message where meshlabserver, xvfb-run or ../shared is absent.
# usage: meshlab_apss.sh LSGRAIN_BINARY SOURCE_DIR [SCAN...]
set -euo pipefail
bin=$1; src=$2; shift 2
scans=$src/../shared/data/scans/eesd-epfl-spherical-harmonics/scans
command -v meshlabserver >/dev/null || { echo "SKIP: meshlabserver not installed (apt-get install meshlab)"; exit 77; }
command -v xvfb-run >/dev/null || { echo "SKIP: xvfb-run not installed (apt-get install xvfb)"; exit 77; }
[ -d "$scans" ] || { echo "SKIP: $scans absent"; exit 77; }
work=$(mktemp -d /tmp/lsgrain-meshlab-XXXX); trap 'rm -rf "$work"' EXIT
"$bin" bench asperity --print-mlx > "$work/apss.mlx"  # the same parameters as ours
files=("$@"); [ ${#files[@]} -gt 0 ] || files=("$scans"/*.stl)
for f in "${files[@]}"; do
  s=$(basename "$f" .stl)
  "$bin" asperity "$f" -o "$work/$s.ours.ply" >/dev/null
  (cd "$work" && xvfb-run -a meshlabserver -i "$f" -o "$work/$s.ml.ply" -m vq -s apss.mlx >/dev/null 2>&1)
done
/usr/bin/python3 - "$work" "$src/scripts" "${files[@]}" <<'PY'
import os, sys
import numpy as np
work, scripts, files = sys.argv[1], sys.argv[2], sys.argv[3:]
sys.path.insert(0, scripts)
import ply_scalar
bad = 0
print(f"{'scan':>8} {'vertices':>8} {'median ours':>12} {'MeshLab':>9} {'rel':>7} {'concave ours':>12} {'MeshLab':>8} {'corr':>7}")
for f in files:
    s = os.path.basename(f)[:-4]
    a, ca = ply_scalar.read(f"{work}/{s}.ours.ply", "curvature")
    b, cb = ply_scalar.read(f"{work}/{s}.ml.ply", "quality")
    index = {tuple(np.round(p, 7)): i for i, p in enumerate(b)}  # match vertices by position
    m = np.array([index.get(tuple(np.round(p, 7)), -1) for p in a])
    ok = m >= 0
    x, y = ca[ok], cb[m[ok]]
    fin = np.isfinite(x) & np.isfinite(y)
    x, y = x[fin], y[fin]
    rel = np.median(x) / np.median(y) - 1
    fo, fm = (x < 0).mean(), (y < 0).mean()
    good = ok.mean() > 0.99 and abs(rel) < 0.05 and abs(fo - fm) < 0.03
    bad += not good
    print(f"{s:>8} {len(x):8d} {np.median(x):12.3f} {np.median(y):9.3f} {rel:+7.4f} {fo:12.4f} {fm:8.4f} {np.corrcoef(x, y)[0, 1]:7.4f}"
          + ("" if good else "  FAIL"))
print("curvature in 1/m (k1 + k2); limits: median within 5 %, concave fraction within 0.03")
sys.exit(1 if bad else 0)
PY
