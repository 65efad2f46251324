#!/usr/bin/python3
"""phi_c and e_c against the number of particles, one line per boundary, from a size-series table.

    /usr/bin/python3 scripts/plot_size_series.py TABLE.csv OUT.png

TABLE.csv: boundary, particles, seed, phi_c_deg, e_c (more columns ignored), e.g.
docs/figures/periodic_size_series.csv (docs/validation.md, "Periodic cell: size"). Points per seed,
a line through each boundary's means. Debian's python3-matplotlib."""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_study  # noqa: E402  (sets the Agg backend; its save: temporary, rename, one line on a full disk)
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: plot_size_series.py TABLE.csv OUT.png")
    try:
        rows = list(csv.DictReader(open(argv[0])))
        pts = [(r["boundary"], int(r["particles"]), float(r["phi_c_deg"]), float(r["e_c"])) for r in rows]
    except (OSError, KeyError, ValueError) as e:
        sys.exit("plot_size_series: %s: %s" % (argv[0], e))
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    for b, style in (("walls", "s--"), ("periodic", "o-")):
        mine = [p for p in pts if p[0] == b]
        ns = sorted({p[1] for p in mine})
        for ax, k, label in ((axs[0], 2, "$\\varphi_c$ (deg)"), (axs[1], 3, "$e_c$ (-)")):
            ax.plot([p[1] for p in mine], [p[k] for p in mine], style[0], mfc="none", color="C0" if b == "periodic" else "C1", alpha=0.6)
            means = [sum(p[k] for p in mine if p[1] == n) / sum(1 for p in mine if p[1] == n) for n in ns]
            ax.plot(ns, means, style, color="C0" if b == "periodic" else "C1", label=b)
            ax.set_ylabel(label)
    for ax in axs:
        ax.set_xscale("log")
        ax.set_xlabel("particles")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axs[0].set_title("critical friction angle (mean over $\\varepsilon_1 \\geq$ 0.4)", fontsize=10)
    axs[1].set_title("critical void ratio (whole specimen)", fontsize=10)
    fig.tight_layout()
    plot_study.save(fig, argv[1])


if __name__ == "__main__":
    main(sys.argv[1:])
