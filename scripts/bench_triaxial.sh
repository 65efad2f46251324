#!/bin/bash
# Triaxial benchmark: wall time and particle-steps/s through all stages for the small
# example and for 1,000 ballast-like particles to 55 % at I <= 1e-3 (target: <= 1 h on 2 cores),
# and an estimate for the paper's 15,000 particles from the measured per-particle-step cost.
#   scripts/bench_triaxial.sh [OUT] [--small-only]        (~30 min on 2 cores; OUT default /tmp/lsgrain-bench-triaxial)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-/tmp/lsgrain-bench-triaxial}; [ "${1:-}" = --small-only ] && out=/tmp/lsgrain-bench-triaxial
exe=${LSGRAIN:-$root/build/apps/lsgrain/lsgrain}
threads=${THREADS:-2}
runs="small:$root/docs/examples/triaxial_small.toml"
case " $* " in *" --small-only "*) ;; *) runs="$runs t1000:$root/docs/examples/triaxial_1000.toml" ;; esac
mkdir -p "$out"
for r in $runs; do
  name=${r%%:*}; cfg=${r#*:}
  rm -rf "${out:?}/$name"
  t0=$(date +%s.%N)
  "$exe" -j "$threads" triaxial "$cfg" --out "$out/$name" > "$out/$name.log" 2>&1 || { tail -3 "$out/$name.log"; exit 1; }
  t1=$(date +%s.%N)
  echo "$t0 $t1" > "$out/$name.time"
done
/usr/bin/python3 - "$out" "$threads" $runs <<'PY'
import json, os, sys
out, threads = sys.argv[1], int(sys.argv[2])
for r in sys.argv[3:]:
    name = r.split(':')[0]
    s = json.load(open(os.path.join(out, name, 'summary.json')))
    t0, t1 = map(float, open(os.path.join(out, name + '.time')).read().split())
    wall, n, steps = t1 - t0, s['particles'], s['steps']
    c = s.get('critical_state', {})
    print('%-6s %5d particles, %d steps in %.1f s wall (%d threads, incl. set-up): %.0f particle-steps/s, %.2f ms/step; '
          'e0 %.3f, phi_p %.1f deg, phi_c %.1f deg, e_c %.3f, max I %.2g (%.2g with the current height)' %
          (name, n, steps, wall, threads, n * steps / wall, 1e3 * wall / steps, s['e0'], s['phi_peak_deg'],
           c.get('phi_c_deg', float('nan')), c.get('e_c', float('nan')), s['max_inertial_number'],
           s.get('max_inertial_number_current_height', float('nan'))))
    if name == 't1000':
        print('RESULT bench triaxial 1000 particles to 55 %%: %.1f min, %.2f of the 1 h target' % (wall / 60, wall / 3600))
        cost = wall / (n * steps)  # s per particle-step, this machine, these threads
        dt0 = s['dt_s'] / s['density_scaling'] ** 0.5  # the same particles at their real density
        paper_shear = 0.55 / (0.01 * dt0)
        ours = 15000 * steps * cost
        print('estimate, 15,000 particles (linear in N at %.2f us per particle-step):' % (1e6 * cost))
        print('  this protocol (density scaling %g, %d steps, I <= 1e-3): %.1f h' % (s['density_scaling'], steps, ours / 3600))
        print('  the paper\'s rate 0.01 1/s at real density (dt %.3g s, %.3g shear steps): %.1f days'
              % (dt0, paper_shear, 15000 * paper_shear * cost / 86400))
PY
