#!/bin/bash
# Sphere control case, lsgrain against YADE's plain-sphere DEM on the same protocol (docs/validation.md):
#   scripts/reference/sphere_control.sh OUT N [THREADS]      (PART=lsgrain or PART=yade: one side only)
# N spheres of radii 8, 9, 10, 11, 12 mm (round robin), frictionless compression to 100 kPa, shear with
# mu = 0.5 at 0.3 1/s (inertial number ~1e-3) to eps1 = 0.55, frictionless rigid walls, local damping 0.3,
# kn = ks = 4e6 N/m. Writes OUT/lsgrain (our run), OUT/yade (YADE's) and prints both summaries.
# PERIODIC=1 adds YADE's run of the same spheres in a periodic cell (no walls) in OUT/yade_periodic.
# BOUNDARY=periodic runs our side in a periodic cell too ([boundary] kind = "periodic", OUT/lsgrain_periodic).
set -euo pipefail
out=${1:?usage: sphere_control.sh OUT N [THREADS]}; n=${2:?N}; j=${3:-1}; part=${PART:-both}
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
exe=${LSGRAIN:-$root/build/apps/lsgrain/lsgrain}
mkdir -p "$out"
/usr/bin/python3 "$here/sphere_meshes.py" "$out/meshes" 8 9 10 11 12
cat > "$out/spheres.toml" <<TOML
# written by scripts/reference/sphere_control.sh
[shapes]
files = ["meshes/s0.stl", "meshes/s1.stl", "meshes/s2.stl", "meshes/s3.stl", "meshes/s4.stl"]
count = $n
nodes = 1000
resolution = 25
units = "m"
[contact]
mode = "deepest"
kn = 4e6
ks = 4e6
restitution = 0.5
friction = 0.5
wall_friction = 0.0
[specimen]
solid_fraction = 0.15
seed = 1
[isotropic]
stress = 1e5
tolerance = 0.01
kinetic_ratio = 1e-8
[shear]
strain_rate = 0.3
axial_strain = 0.55
[servo]
max_speed = 0.5
[integration]
local_damping = 0.3
[output]
every = 2000
checkpoint_every = 50000
TOML
ours=lsgrain; cfg=spheres.toml
if [ "${BOUNDARY:-walls}" = periodic ]; then
  ours=lsgrain_periodic; cfg=spheres_periodic.toml
  sed -e '/^wall_friction/d' -e 's/^\[isotropic\]/[boundary]\nkind = "periodic"\n[isotropic]/' "$out/spheres.toml" > "$out/$cfg"
fi
if [ "$part" != yade ] && { [ ! -f "$out/$ours/summary.json" ] || [ "$(python3 -c "import json;print(json.load(open('$out/$ours/summary.json'))['stage'])")" != done ]; }; then
  resume=""; [ -f "$out/$ours/checkpoint.bin" ] && resume=--resume
  /usr/bin/time -f "lsgrain ($ours): %e s" "$exe" -j "$j" triaxial "$out/$cfg" --out "$out/$ours" $resume
fi
if [ "$part" = lsgrain ]; then :
elif command -v yade >/dev/null; then
  N=$n OUT="$out/yade" /usr/bin/time -f "yade: %e s" yade -j"$j" -n -x "$here/yade_triaxial_spheres.py" > "$out/yade.log" 2>&1 || { tail -5 "$out/yade.log"; exit 1; }
  grep "yade:" "$out/yade.log"
else
  echo "yade not installed (scripts/setup.sh --bench): lsgrain side only"
fi
if [ "${PERIODIC:-0}" = 1 ] && [ "$part" != lsgrain ] && command -v yade >/dev/null; then
  N=$n OUT="$out/yade_periodic" /usr/bin/time -f "yade periodic: %e s" yade -j"$j" -n -x "$here/yade_periodic_spheres.py" > "$out/yade_periodic.log" 2>&1 ||
    { tail -5 "$out/yade_periodic.log"; exit 1; }
  grep "yade periodic:" "$out/yade_periodic.log"
fi
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
o = sys.argv[1]
for name in ('lsgrain', 'lsgrain_periodic', 'yade', 'yade_periodic'):
    p = os.path.join(o, name, 'summary.json')
    if os.path.exists(p):
        s = json.load(open(p)); c = s['critical_state']
        print('%-16s N=%d e0 %.3f phi_peak %.1f deg phi_c %.1f deg e_c %.3f (%d rows at eps1 >= 0.4)' %
              (name, s['particles'], s['e0'], s['phi_peak_deg'], c['phi_c_deg'], c['e_c'], c['rows']))
PY
