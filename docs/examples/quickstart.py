"""lsgrain from Python: measure a particle, abrade it, plot its angularity against mass loss.

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/quickstart.py [OUT_DIR]

Writes OUT_DIR/alpha_p_vs_mass_loss.png (default: the current folder). docs/python.md has more.
"""
import os
import sys

import matplotlib.pyplot as plt

import lsgrain

here = os.path.dirname(os.path.abspath(__file__))
scan = os.path.join(here, "..", "..", "assets", "particles", "ballast_000.stl")
out = sys.argv[1] if len(sys.argv) > 1 else "."

# A mesh (metres) becomes a level set at 30 voxels per equivalent diameter; measure it.
particle = lsgrain.make_particle(scan, resolution=30)
fresh = lsgrain.measure(particle)
print(f"{fresh.name}: D_eq {fresh.deq_m * 1e3:.1f} mm, F {fresh.flakiness:.2f}, E {fresh.elongation:.2f}, "
      f"alpha_p {fresh.alpha_p_deg:.1f} deg")

# Abrade it by Firey's law to the paper's levels, measuring each.
levels = lsgrain.abrade_to_levels(particle, [2.5, 5, 10, 20, 30],
                                  progress=lambda p: print(f"\r  {p.text}", end=""))
print()
records = [lsgrain.measure(level.grid) for level in levels]
for level, r in zip(levels, records):
    print(f"  A {level.mass_loss_pct:5.2f} %: alpha_p {r.alpha_p_deg:5.1f} deg, sphericity {r.sphericity:.3f}")

fig, ax = plt.subplots(figsize=(4.5, 3.2), dpi=120)
ax.plot([l.mass_loss_pct for l in levels], [r.alpha_p_deg for r in records], "o-")
ax.set_xlabel("mass loss A (%)")
ax.set_ylabel("angularity alpha_p (deg)")
ax.set_title(f"{fresh.name}, Firey abrasion")
fig.tight_layout()
fig.savefig(os.path.join(out, "alpha_p_vs_mass_loss.png"))
print("wrote", os.path.join(out, "alpha_p_vs_mass_loss.png"))
