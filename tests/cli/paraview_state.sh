#!/usr/bin/env bash
# scripts/paraview_state.py on a small triaxial run (analysed: force chains) in pvpython under Xvfb:
# it writes a ParaView state and a PNG of three views; the PNG is not blank (every view has
# coloured pixels and variance), and the state loads again in pvpython with every source.
# Skips (77) without pvpython (Debian: python3-paraview) or Xvfb.
# usage: paraview_state.sh LSGRAIN SOURCE_DIR WORKDIR
set -u
bin=$1 src=$2 work=$3
command -v pvpython > /dev/null || { echo "SKIP: no pvpython (Debian: apt-get install paraview python3-paraview)"; exit 77; }
command -v xvfb-run > /dev/null || { echo "SKIP: no xvfb-run (Debian: apt-get install xvfb xauth)"; exit 77; }
/usr/bin/python3 -c "import matplotlib" 2> /dev/null || { echo "SKIP: no matplotlib for /usr/bin/python3 (reads the PNG)"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$bin" generate --out shapes --count 2 --seed 3 > /dev/null 2>&1 || { echo "FAIL: lsgrain generate"; exit 1; }
printf '[shapes]\nfiles = ["shapes/ballast_000.stl", "shapes/ballast_001.stl"]\ncopies = 6\nnodes = 200\nresolution = 20\n' > run.toml
printf '[shear]\nstrain_rate = 0.05\naxial_strain = 0.03\n[specimen]\nsolid_fraction = 0.04\n[contact]\nmode = "deepest"\nrestitution = 0.5\n' >> run.toml
printf '[output]\nevery = 100\ncontacts_every = 500\ncheckpoint_every = 100000\n[integration]\ndensity_scaling = 100.0\n' >> run.toml
"$bin" triaxial run.toml --out run > run.log 2>&1 || { echo "FAIL: lsgrain triaxial: $(tail -2 run.log)"; exit 1; }
"$bin" analyze run > analyze.log 2>&1 || { echo "FAIL: lsgrain analyze: $(tail -2 analyze.log)"; exit 1; }
xvfb=(xvfb-run -a -s "-screen 0 1800x600x24 -noreset")  # -noreset: shared/bench/clients/README.md (pitfalls)
fail=0
say() { echo "$1 $2"; [ "$1" = ok ] || fail=1; }
"${xvfb[@]}" pvpython --force-offscreen-rendering "$src/scripts/paraview_state.py" run --png run.png --state run.pvsm > pv.log 2>&1
rc=$?
[ $rc -eq 0 ] && [ -s run.png ] && [ -s run.pvsm ] && say ok "$(grep -o 'paraview_state.py: .*' pv.log)" || say FAIL "pvpython exit $rc: $(tail -5 pv.log)"
# The PNG: three 600x600 views, each with variance and with coloured (saturated) pixels: viridis
# bodies, inferno chains, the chart's two lines.
/usr/bin/python3 - run.png <<'PY' || fail=1
import sys
import matplotlib.image as mpimg
img = mpimg.imread(sys.argv[1])[..., :3]
h, w = img.shape[:2]
bad = 0
print("png %dx%d" % (w, h))
for k, name in enumerate(["bodies by speed", "force chains by |f_n|", "timeseries chart"]):
    part = img[:, k * w // 3:(k + 1) * w // 3]
    sat = part.max(axis=2) - part.min(axis=2)
    coloured = int((sat > 0.25).sum())
    ok = part.std() > 0.02 and coloured > 200  # a blank or grey-only view fails both
    print("%s %s: std %.3f, %d coloured pixels, %d distinct colours" % ("ok  " if ok else "FAIL", name, part.std(), coloured,
          len({tuple(p) for p in (part[::4, ::4].reshape(-1, 3) * 255).astype(int)})))
    bad += not ok
sys.exit(1 if bad or w != 1800 or h != 600 else 0)
PY
# The state loads in a fresh pvpython with its sources and renders again.
cat > load.py <<'PY'
import os, sys
import paraview.simple as pv
pv.LoadState(sys.argv[1])
names = sorted(k[0] for k in pv.GetSources())
layouts = list(pv.GetLayouts().values())
pv.SaveScreenshot(sys.argv[2], layouts[0], SaveAllViews=1, ImageResolution=[1800, 600])
os.write(1, ("STATE sources=%s layouts=%d png=%d\n" % (",".join(names), len(layouts), os.path.getsize(sys.argv[2]))).encode())
PY
"${xvfb[@]}" pvpython --force-offscreen-rendering load.py run.pvsm reloaded.png > load.log 2>&1
line=$(grep '^STATE' load.log)
[[ "$line" == *"bodies,force_chains,timeseries,walls"* ]] && [ -s reloaded.png ] && say ok "state reloads: $line" || say FAIL "state: $(tail -5 load.log)"
exit $fail
