#!/usr/bin/env bash
# Sphere control case against YADE's plain-sphere DEM on the identical protocol
# (scripts/reference/sphere_control.sh): 300 spheres of radii 8-12 mm, frictionless compression to
# 100 kPa, shear with mu = 0.5 to eps1 = 0.55 between frictionless walls. Asserts the critical state
# (means over eps1 >= 0.4) of the two codes: |phi_c difference| <= 3 deg and |e_c difference| <= 0.05.
# Tolerances: single specimens this small scatter: measured, the codes differ by 1.7 deg and 0.025
# at 300 spheres and by 0.3 deg and 0.004 at 1000 (docs/validation.md); 96-particle specimens moved
# by ~2 deg and ~0.07 between builds that differed only in the last bits of the normals.
# ~8 min on one core (label long). Skips (exit 77) where yade is not installed.
# usage: sphere_control_yade.sh LSGRAIN_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
command -v yade >/dev/null || { echo "SKIP: yade not installed (scripts/setup.sh --bench)"; exit 77; }
rm -rf "$work"
LSGRAIN="$bin" bash "$src/scripts/reference/sphere_control.sh" "$work" 300 1
/usr/bin/python3 - "$work" <<'PY'
import json, sys
o = sys.argv[1]
a = json.load(open(o + '/lsgrain/summary.json'))['critical_state']
b = json.load(open(o + '/yade/summary.json'))['critical_state']
dphi, de = a['phi_c_deg'] - b['phi_c_deg'], a['e_c'] - b['e_c']
print('phi_c lsgrain - yade = %+.2f deg, e_c difference %+.4f' % (dphi, de))
sys.exit(0 if abs(dphi) <= 3 and abs(de) <= 0.05 else 1)
PY
