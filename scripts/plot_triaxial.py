#!/usr/bin/python3
"""Figures of a triaxial run (lsgrain triaxial): the paper's Fig. 9 from RUN/timeseries.csv.

    /usr/bin/python3 scripts/plot_triaxial.py RUN [RUN2 ...] [--out fig9.png]

Top: stress ratio q/p against the axial strain eps1; bottom: volumetric strain eps_v = ln(V0/V)
(dilation negative) against eps1; one curve per run (its folder name), shear stage only.
Reads only the CSV (numpy, matplotlib; Debian python3-numpy, python3-matplotlib).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run):
    with open(os.path.join(run, "timeseries.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["stage"] in ("1", "2")]
    return ([float(r["eps1"]) for r in rows], [float(r["q_over_p"]) for r in rows], [float(r["eps_v"]) for r in rows])


def main(argv):
    out = None
    if "--out" in argv:
        k = argv.index("--out")
        out = argv[k + 1]
        del argv[k:k + 2]
    if not argv:
        sys.exit("usage: plot_triaxial.py RUN [RUN2 ...] [--out fig9.png]")
    out = out or os.path.join(argv[0], "fig9_triaxial.png")
    fig, (a, b) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    for run in argv:
        e1, qp, ev = load(run)
        if not e1:
            sys.exit("%s: no shear-stage rows in timeseries.csv" % run)
        name = os.path.basename(os.path.normpath(run))
        a.plot([100 * x for x in e1], qp, label=name)
        b.plot([100 * x for x in e1], [100 * x for x in ev], label=name)
    a.set_ylabel("q/p (-)")
    b.set_ylabel("volumetric strain $\\varepsilon_v$ (%)")
    b.set_xlabel("axial strain $\\varepsilon_1$ (%)")
    a.legend()
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=150)
    os.replace(tmp, out)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1:])
