#!/usr/bin/python3
"""Figures of a triaxial run (lsgrain triaxial): the paper's Fig. 9 from RUN/timeseries.csv.

    /usr/bin/python3 scripts/plot_triaxial.py RUN [RUN2 ...] [--out fig9.png]

Top: stress ratio q/p against the axial strain eps1; bottom: volumetric strain eps_v = ln(V0/V)
(negative = dilation: V > V0) against eps1; one curve per run, labelled with its folder name and,
from its summary.json, its particles, shapes and D50; shear stage only.
Reads only the CSV (numpy, matplotlib; Debian python3-numpy, python3-matplotlib).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run):
    """eps1, q/p (Eq. 7 with the wall contacts: q_over_p_with_walls, q_over_p before the rename of
    docs/micro.md "Two stresses") and eps_v of the shear rows of RUN/timeseries.csv."""
    with open(os.path.join(run, "timeseries.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["stage"] in ("1", "2")]
    qp = "q_over_p_with_walls" if rows and "q_over_p_with_walls" in rows[0] else "q_over_p"
    return ([float(r["eps1"]) for r in rows], [float(r[qp]) for r in rows], [float(r["eps_v"]) for r in rows])


def run_label(run):
    """The run's folder name and, from its summary.json where present, what the specimen is."""
    name = os.path.basename(os.path.normpath(run))
    try:
        with open(os.path.join(run, "summary.json")) as f:
            s = json.load(f)
        cell = s.get("config", {}).get("boundary", {}).get("kind") == "periodic"
        return "%s: %d particles (%d shapes), $D_{50}$ = %.1f mm%s" % (name, s["particles"], s["shapes"], 1e3 * s["D50_m"],
                                                                ", periodic cell" if cell else "")
    except (OSError, KeyError, TypeError, ValueError):
        return "run %s" % name


def figure(runs):
    """Fig. 9: q/p (Eq. 7 with the wall contacts) and eps_v = ln(V0/V) against eps1, one curve per run."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(6.5, 7), sharex=True)
    for run in runs:
        e1, qp, ev = load(run)
        if not e1:
            sys.exit("%s: no shear-stage rows in timeseries.csv" % run)
        name = run_label(run)
        a.plot([100 * x for x in e1], qp, label=name)
        b.plot([100 * x for x in e1], [100 * x for x in ev], label=name)
    a.set_ylabel("stress ratio q/p, Eq. 7 with walls (-)")
    b.set_ylabel("volumetric strain $\\varepsilon_v$ = ln($V_0/V$) (%)\nnegative = dilation, positive = contraction")
    b.axhline(0, color="0.5", lw=0.6)
    b.set_xlabel("axial strain $\\varepsilon_1$ (%)")
    a.set_title("(a) stress ratio q/p (Love-Weber stress, Eq. 7, with any wall contacts), shear stage", fontsize=9)
    b.set_title("(b) volumetric strain $\\varepsilon_v$ (negative = dilation)", fontsize=9)
    a.legend(fontsize=8, title="run folder: specimen", title_fontsize=8)
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def main(argv):
    out = None
    if "--out" in argv:
        k = argv.index("--out")
        out = argv[k + 1]
        del argv[k:k + 2]
    if not argv:
        sys.exit("usage: plot_triaxial.py RUN [RUN2 ...] [--out fig9.png]")
    out = out or os.path.join(argv[0], "fig9_triaxial.png")
    fig = figure(argv)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=150)
    os.replace(tmp, out)
    plt.close(fig)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1:])
