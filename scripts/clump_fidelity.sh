#!/usr/bin/env bash
# Fidelity of sphere clumps against their level-set grains (docs/clumps.md "Fidelity"):
#   scripts/clump_fidelity.sh OUT [RESOLUTION]
# abrades the bundled grains (assets/particles) to 30 % at RESOLUTION voxels per D_eq (default 50,
# the paper's), then builds clumps of the fresh (A00.0) and 30 % (A30.0) grids at volume errors
# of 5, 2 and 1 % and prints a markdown table: spheres per clump and the errors achieved.
set -euo pipefail
out=${1:?usage: clump_fidelity.sh OUT [RESOLUTION]}; res=${2:-50}
root=$(cd "$(dirname "$0")/.." && pwd); exe=${LSGRAIN:-$root/build/apps/lsgrain/lsgrain}
mkdir -p "$out"
[ -f "$out/abrasion/abrasion.csv" ] || "$exe" abrade "$root"/assets/particles/ballast_0*.stl --levels 30 -N "$res" --out "$out/abrasion"
for e in 0.05 0.02 0.01; do
  [ -f "$out/clumps_$e/clumps.csv" ] || "$exe" export clumps "$out"/abrasion/*.vdb --volume-error $e --formats csv --out "$out/clumps_$e" > "$out/clumps_$e.log" 2>&1
done
/usr/bin/python3 - "$out" "$res" <<'PY'
import csv, statistics as st, sys
out, res = sys.argv[1], sys.argv[2]
print(f"| grains ({res} voxels/D_eq) | volume error target | spheres: median (min-max) | volume error achieved, mean | inertia error, mean (max) | alpha_p error, mean abs (max abs) | surface error / D_eq, mean |")
print("|---|---|---|---|---|---|---|")
for level, name in (("A00.0", "fresh"), ("A30.0", "30 %")):
    for e in ("0.05", "0.02", "0.01"):
        rows = [r for r in csv.DictReader(open(f"{out}/clumps_{e}/clumps.csv")) if r["grid"] == level]
        n = [int(r["spheres"]) for r in rows]
        ve = [abs(float(r["volume_error"])) for r in rows]
        ie = [float(r["inertia_error"]) for r in rows]
        ae = [abs(float(r["alpha_p_error_deg"])) for r in rows]
        se = [float(r["surface_error_m"]) / (6 * float(r["volume_grain_m3"]) / 3.141592653589793) ** (1 / 3) for r in rows]
        print(f"| {name} ({len(rows)}) | {float(e):.0%} | {st.median(n):.0f} ({min(n)}-{max(n)}) | {st.mean(ve):.2%} | {st.mean(ie):.1%} ({max(ie):.1%}) | "
              f"{st.mean(ae):.2f} deg ({max(ae):.2f}) | {st.mean(se):.3f} |")
PY
