#!/usr/bin/env bash
# scripts/paraview_state.py on a small triaxial run: it writes vtk/run.pvsm and a PNG; a second
# ParaView process loads the state, finds the bodies coloured by speed, the force chains by the
# normal force, the walls as a wireframe and the time series against eps1, and renders a PNG that is
# not blank (the colours of the bodies and the chains are in it). A folder without vtk/ is one line,
# exit 1, no state written. Skips (77) where ParaView's Python or a display (xvfb-run) is missing.
# usage: paraview_state.sh LSGRAIN SCRIPTS_DIR WORKDIR
set -u
bin=$1 scripts=$2 work=$3
py=""
if /usr/bin/python3 -c "import paraview.simple" 2>/dev/null; then py=/usr/bin/python3
elif command -v pvpython >/dev/null; then py=pvpython
fi
[ -n "$py" ] || { echo "skip: no ParaView Python (python3-paraview or pvpython)"; exit 77; }
# The whole test on one virtual display where xvfb-run is there (a DISPLAY may be set without a
# server behind it; one server for all the ParaView calls). Two `xvfb-run -a` started at once can
# pick the same display, and the first to end takes the server from the other: this test takes a
# number of its own (from its PID, away from -a's 99, 100, ...) and starts again on another when
# the server does not start or its first render fails, up to four times.
if [ -z "${LSGRAIN_IN_XVFB:-}" ] && command -v xvfb-run >/dev/null; then
  mark=$(mktemp)
  for try in 1 2 3 4; do
    : > "$mark"
    LSGRAIN_IN_XVFB=$mark xvfb-run -n $((200 + ($$ + try * 997) % 5000)) -s "-screen 0 1920x1200x24 -noreset" bash "$0" "$@"; rc=$?
    if [ "$(cat "$mark")" = rendered ]; then rm -f "$mark"; exit $rc; fi
    sleep $((try + RANDOM % 3))
  done
  rm -f "$mark"; echo "skip: ParaView could not render on a virtual display (xvfb-run, 4 tries)"; exit 77
fi
# ParaView's Python; a run that lost its display ("bad X server connection": the environment, not
# the script) is run again, twice at most, then the test skips.
run_pv() {
  local out err in rc t
  out=$(mktemp); err=$(mktemp); in=$(mktemp)
  if [ "${1:-}" = - ]; then cat > "$in"; fi
  for t in 1 2 3; do
    "$py" "$@" < "$in" > "$out" 2> "$err"; rc=$?
    if [ $rc -eq 0 ] || ! grep -q "bad X server connection" "$err"; then cat "$out"; cat "$err" >&2; rm -f "$out" "$err" "$in"; return $rc; fi
    sleep 2
  done
  rm -f "$out" "$err" "$in"; echo "skip: ParaView lost its display three times (bad X server connection)" >&2; exit 77
}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# can this ParaView render here at all? (twice: a display server may still be starting)
probe() {
  run_pv - > probe.log 2>&1 <<'PY'
from paraview.simple import Sphere, Show, Render, GetActiveViewOrCreate, SaveScreenshot
Show(Sphere()); Render(); SaveScreenshot("probe.png", GetActiveViewOrCreate("RenderView"), ImageResolution=[64, 64])
PY
}
if ! probe; then
  [ -n "${LSGRAIN_IN_XVFB:-}" ] && { echo "this virtual display does not render: $(grep -m1 -i 'error' probe.log | cut -c1-160)"; exit 1; }
  echo "skip: ParaView cannot render here (no display and no xvfb-run): $(grep -m1 -i 'error' probe.log | cut -c1-160)"; exit 77
fi
[ -n "${LSGRAIN_IN_XVFB:-}" ] && echo rendered > "$LSGRAIN_IN_XVFB"
"$bin" generate --out shapes --count 1 --seed 3 > /dev/null 2>&1 || { echo "FAIL: lsgrain generate"; exit 1; }
printf '[shapes]\nfiles = ["shapes/ballast_000.stl"]\ncopies = 8\nnodes = 200\nresolution = 20\n' > run.toml
printf '[shear]\nstrain_rate = 0.0015\naxial_strain = 0.02\n[specimen]\nsolid_fraction = 0.04\n[contact]\nmode = "deepest"\nrestitution = 0.5\n' >> run.toml
printf '[output]\nevery = 100\ncheckpoint_every = 100000\n[integration]\ndensity_scaling = 100.0\n' >> run.toml
"$bin" -j 1 triaxial run.toml --out run > run.log 2>&1 || { echo "FAIL: the run: $(tail -2 run.log)"; exit 1; }
fail=0
say() { echo "$1 $2"; [ "$1" = ok ] || fail=1; }
run_pv "$scripts/paraview_state.py" run --png made.png > made.log 2>&1
[ -s run/vtk/run.pvsm ] && [ -s made.png ] && say ok "run/vtk/run.pvsm and made.png written" || say FAIL "no state or PNG: $(grep -v '^ *[0-9]* *0x' made.log | tail -3)"
run_pv "$scripts/paraview_state.py" --check run/vtk/run.pvsm --png loaded.png > check.log 2>&1
grep -v '^ *[0-9]* *0x' check.log
for want in "RenderView: speed: Surface, coloured by speed_m_per_s" "RenderView: force chains: Surface, coloured by normal_force_N" \
            "RenderView: walls.pvd: Wireframe" "XYChartView: timeseries.csv: x eps1, series q_over_p_with_walls void_ratio eps_v"; do
  grep -qF "$want" check.log && say ok "loaded state: '$want'" || say FAIL "loaded state lacks '$want'"
done
# The rendered PNG: white background; count the pixels that are neither white nor grey (coloured
# bodies and chains) and the distinct colours. A blank or black image has < 100 colours.
run_pv - loaded.png > png.log 2>&1 <<'PY'
import sys
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkPNGReader(); r.SetFileName(sys.argv[1]); r.Update()
img = r.GetOutput(); w, h, _ = img.GetDimensions()
a = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
coloured = ((a.max(axis=1) - a.min(axis=1)) > 40).mean()
colours = len({tuple(p) for p in a[::7]})
print(f"png {w}x{h}: {100 * coloured:.1f} % coloured pixels, {colours} colours")
sys.exit(0 if w == 1600 and h == 1000 and coloured > 0.02 and colours > 100 else 1)
PY
[ $? -eq 0 ] && say ok "$(grep png png.log)" || say FAIL "loaded.png is blank or the wrong size: $(tail -2 png.log)"
# not a run folder: one line, exit 1, nothing written
mkdir -p empty
run_pv "$scripts/paraview_state.py" empty > bad.out 2> bad.err; rc=$?
lines=$(grep -v '^ *[0-9]* *0x' bad.err | grep -c .)
[ $rc -eq 1 ] && [ "$lines" -eq 1 ] && [ ! -e empty/vtk ] && say ok "not a run folder: exit 1, '$(cat bad.err)'" || say FAIL "not a run folder: rc $rc, $lines lines: $(head -3 bad.err)"
exit $fail
