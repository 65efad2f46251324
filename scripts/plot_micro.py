#!/usr/bin/python3
"""Micromechanics figures of a triaxial run (paper Figs. 13-17), from its CSV files only.

    /usr/bin/python3 scripts/plot_micro.py RUN [--out DIR]

Reads RUN/micro.csv (written by lsgrain triaxial at every output row), RUN/analysis/normals.csv
and RUN/analysis/summary.json (lsgrain analyze RUN) and the last contact snapshot
RUN/contacts/contacts_STEP.csv. Writes to DIR (default RUN/analysis):
  fig13_subnetworks.png  q^j/p^j and w^j of the alpha_c groups against eps1 (shear stage); a group's
                         ratio only where it carries w^j >= 1 % of p, a group never reaching 1 % not drawn
  fig14_critical.png     (q^j/p^j)_c and w^j_c per alpha_c group (critical-state means)
  fig15_friction.png     I_m = mean f_t / mean f_n, mean(f_t/f_n) and the sliding fraction against eps1
  fig16_force_chains.png force chains of the last snapshot, centroid -> contact point, projected
                         on the x-z plane (equal axes, the figure sized to the specimen), width and
                         colour by f_n / mean f_n
  fig17_anisotropy.png   a_c, a_n, a_t, a_cf, a_s, their sum and q/p against eps1
  rose_normals.png       contact-normal density against the angle from the axial direction z,
                         averaged over azimuth and drawn in a vertical (x-z) plane, 10-degree bars,
                         at the start of shear and at the last snapshot
Each figure is made by a function returning the matplotlib Figure (fig13 ... rose), saved by main.
Debian python3-matplotlib, python3-numpy.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

GROUPS = ["0_10", "10_20", "20_30", "30_40", "40_50", "50_60", "60_70", "70_80"]
MIN_W = 0.01  # a group carrying under 1 % of p has a meaningless ratio (p^j ~ 0): not drawn (Figs. 13, 14)
EPS1 = "axial strain $\\varepsilon_1$ (%)"
ROSE_BIN_DEG = 10  # the rose's bars: equal angles from the vertical


def rows(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f)]


def save(fig, path, tight=True):
    if tight:
        fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=150)
    os.replace(tmp, path)
    plt.close(fig)
    print(path)


def qp_bodies(r):
    """q/p of the body contacts (Eq. 7) of a micro.csv row or of summary.json's critical_state:
    q_over_p_bodies, called q_over_p by the versions before the rename of docs/micro.md "Two stresses"."""
    return float(r["q_over_p_bodies"] if "q_over_p_bodies" in r else r["q_over_p"])


def label(g):
    a, b = g.split("_")
    return "%s-%s deg" % (a, b)


def fig13(micro):
    """q^j/p^j (where w^j >= MIN_W) and w^j per alpha_c group against eps1 (%)."""
    e1 = [100 * float(r["eps1"]) for r in micro]
    cmap = plt.get_cmap("viridis")
    fig, (a, b) = plt.subplots(2, 1, figsize=(8.4, 7), sharex=True)
    for k, g in enumerate(GROUPS):
        w = [float(r["w_" + g]) for r in micro]
        if max(w) < MIN_W:
            continue  # the group carries (almost) nothing at every row: neither its ratio nor its weight drawn
        c = cmap(k / (len(GROUPS) - 1))
        a.plot(e1, [float(r["qp_" + g]) if wk >= MIN_W else float("nan") for r, wk in zip(micro, w)], color=c, label=label(g))
        b.plot(e1, w, color=c, label=label(g))
    a.plot(e1, [qp_bodies(r) for r in micro], "k--", label="q/p (bodies)")
    a.set_ylabel("$q^j/p^j$ (-), where $w^j \\geq$ 1 %")
    b.set_ylabel("weight $w^j = p^j/p$ (-)")
    b.set_xlabel(EPS1 + "\ngroups with $w^j$ < 1 % at every row not drawn")
    b.set_ylim(bottom=0)
    a.legend(fontsize=8, title="$\\alpha_c$ group", title_fontsize=9, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    return fig


def fig14(cs):
    """(q^j/p^j)_c and w^j_c per group from analysis/summary.json's critical_state."""
    mid = [5 + 10 * k for k in range(len(GROUPS))]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    kept = [(m, cs["qp_" + g]) for m, g in zip(mid, GROUPS) if cs["w_" + g] >= MIN_W]
    a.plot([m for m, _ in kept], [v for _, v in kept], "o-", label="$(q^j/p^j)_c$ (groups with $w^j_c \\geq$ 1 %)")
    a.axhline(qp_bodies(cs), color="k", ls="--", label="$(q/p)_c$ (bodies)")
    b.bar(mid, [cs["w_" + g] for g in GROUPS], width=8, label="$w^j_c$")
    for ax, y in ((a, "$(q^j/p^j)_c$ (-)"), (b, "$w^j_c$ (-)")):
        ax.set_xlabel("contact deviation angle $\\alpha_c$ (deg, group centre)")
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
        ax.legend()
    return fig


def fig15(micro):
    e1 = [100 * float(r["eps1"]) for r in micro]
    fig, a = plt.subplots(figsize=(6.5, 4))
    a.plot(e1, [float(r["I_m"]) for r in micro], label="$I_m$ = mean $f_t$ / mean $f_n$")
    a.plot(e1, [float(r["mean_ft_over_fn"]) for r in micro], label="mean($f_t/f_n$)")
    a.plot(e1, [float(r["sliding_fraction"]) for r in micro], label="sliding fraction")
    a.set_xlabel(EPS1)
    a.set_ylabel("(-)")
    a.grid(alpha=0.3)
    a.legend()
    return fig


def fig17(micro):
    e1 = [100 * float(r["eps1"]) for r in micro]
    fig, a = plt.subplots(figsize=(6.5, 4))
    for name, style in (("a_c", "-"), ("a_n", "-"), ("a_t", "-"), ("a_cf", "-"), ("a_s", "-"), ("anisotropy_sum", "k-")):
        a.plot(e1, [float(r[name]) for r in micro], style, label=name.replace("anisotropy_sum", "sum (Eq. 11)"))
    a.plot(e1, [qp_bodies(r) for r in micro], "k--", label="q/p (Eq. 7, bodies)")
    a.set_xlabel(EPS1)
    a.set_ylabel("contribution to q/p (-)")
    a.grid(alpha=0.3)
    a.legend(fontsize=8, ncol=2)
    return fig


def read_snapshot(path):
    """The metadata of a contacts_STEP.csv's "# time_s=... eps1=..." line and its body-body contacts."""
    with open(path) as f:
        meta = {}
        for item in f.readline().lstrip("#").split():
            if "=" in item:
                k, v = item.split("=", 1)
                meta[k] = v
        return meta, [r for r in csv.DictReader(f) if int(r["b"]) >= 0]


def fig16(path):
    """Force chains of one contact snapshot, x-z projection: equal axes filling a figure of the
    specimen's aspect ratio, the colour bar as tall as the axes."""
    meta, cs = read_snapshot(path)
    fn = [math.sqrt(sum(float(r["fn" + k + "_N"]) ** 2 for k in "xyz")) for r in cs]
    mean = sum(fn) / len(fn) if fn and sum(fn) > 0 else 1
    segs, val = [], []
    for r, f_ in zip(cs, fn):
        px, pz = float(r["x_m"]), float(r["z_m"])
        for side in ("ra", "rb"):
            cx, cz = px - float(r[side + "x_m"]), pz - float(r[side + "z_m"])
            segs.append([(cx, cz), (px, pz)])
            val.append(f_ / mean)
    xs = [p[0] for s in segs for p in s] or [0.0, 1.0]
    zs = [p[1] for s in segs for p in s] or [0.0, 1.0]
    span = max(max(xs) - min(xs), max(zs) - min(zs), 1e-9)
    pad = 0.03 * span
    x0, x1, z0, z1 = min(xs) - pad, max(xs) + pad, min(zs) - pad, max(zs) + pad
    aspect = (z1 - z0) / (x1 - x0)
    # Axes of about 25 square inches in the specimen's proportions (sides 1.5 to 8 in), fixed margins
    # for the labels and the colour bar; equal axes fill the box (the data limits take up the clamp).
    w = min(8.0, max(1.5, math.sqrt(25 / aspect)))
    h = min(8.0, max(1.5, w * aspect))
    left, right, bottom, top, gap, bar = 0.75, 0.95, 0.55, 0.4, 0.12, 0.16
    W, H = left + w + right, bottom + h + top
    fig = plt.figure(figsize=(W, H))
    a = fig.add_axes([left / W, bottom / H, w / W, h / H])
    cax = fig.add_axes([(left + w + gap) / W, bottom / H, bar / W, h / H])
    lc = LineCollection(segs, linewidths=[0.3 + 1.2 * v for v in val], cmap="inferno_r", array=val)
    lc.set_clim(0, 3)
    a.add_collection(lc)
    a.set_xlim(x0, x1)
    a.set_ylim(z0, z1)
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x (m)")
    a.set_ylabel("z (m), axial")
    eps1 = float(meta["eps1"]) if "eps1" in meta else float("nan")
    a.set_title("force chains at $\\varepsilon_1$ = %.2f (x-z projection, step %s)" % (eps1, meta.get("step", "?")), fontsize=10)
    fig.colorbar(lc, cax=cax, label="$f_n / \\bar f_n$ (-)")
    return fig


def rose_bins(sel):
    """Density per ROSE_BIN_DEG band of the angle from the vertical, from normals.csv's rows of one
    snapshot (equal-area bands in cos theta x azimuth bins): averaged over azimuth, then spread over
    the equal-angle bands by solid angle (the density is per unit solid angle, 1 = isotropic)."""
    band = {}
    for r in sel:
        band.setdefault((float(r["cos_theta_from"]), float(r["cos_theta_to"])), []).append(float(r["density"]))
    out = []
    for k in range(90 // ROSE_BIN_DEG):
        t0, t1 = math.radians(k * ROSE_BIN_DEG), math.radians((k + 1) * ROSE_BIN_DEG)
        c_hi, c_lo = math.cos(t0), math.cos(t1)
        s = sum(max(0.0, min(c_hi, hi) - max(c_lo, lo)) * sum(d) / len(d) for (lo, hi), d in band.items())
        out.append(s / (c_hi - c_lo))
    return out


def rose(nr):
    """Contact-normal roses at the start of shear and at the last snapshot: 10-degree bars in a
    vertical plane, z (axial) up; mirrored left-right and up-down (n and -n folded, azimuth averaged)."""
    shear = sorted({int(r["step"]) for r in nr if r["stage"] == "1"}) or sorted({int(r["step"]) for r in nr})
    snaps = [[r for r in nr if int(r["step"]) == step] for step in (shear[0], shear[-1])]
    dens = [rose_bins(sel) for sel in snaps]
    top = max(max(d) for d in dens + [[1.0]]) * 1.05  # the same radial scale in both panels
    rings = [0.5 * k for k in range(1, int(top / 0.5) + 1)]
    fig = plt.figure(figsize=(7.2, 4.6))
    width = math.radians(ROSE_BIN_DEG)
    for k, (sel, d) in enumerate(zip(snaps, dens)):
        a = fig.add_subplot(1, 2, k + 1, projection="polar")
        a.set_theta_zero_location("N")
        a.set_theta_direction(-1)  # clockwise: +x to the right of +z
        # one bar per 10-degree bin around the circle: the angle from the vertical t, folded into [0, 90]
        for i in range(360 // ROSE_BIN_DEG):
            t = (i + 0.5) * ROSE_BIN_DEG % 180
            a.bar(math.radians((i + 0.5) * ROSE_BIN_DEG), d[int(min(t, 180 - t) // ROSE_BIN_DEG)], width=width,
                  color="C0", alpha=0.7, edgecolor="k", linewidth=0.3)
        a.plot([x * math.pi / 90 for x in range(181)], [1.0] * 181, "r--", lw=0.9, label="isotropic (density 1)")
        a.set_ylim(0, top)
        a.set_yticks(rings)
        a.set_yticklabels([])  # no radial labels over the bars: the rings are named under the rose
        a.set_thetagrids([0, 90, 180, 270], ["z (axial)", "x", "\u2212z", "\u2212x"])
        a.tick_params(axis="x", pad=2, labelsize=8)
        a.set_title("$\\varepsilon_1$ = %.1f %%" % (float(sel[0]["eps1"]) * 100), fontsize=9, pad=16)
        a.set_xlabel("rings: density %s" % ", ".join("%g" % r for r in rings), fontsize=8)
    fig.axes[0].legend(loc="upper left", bbox_to_anchor=(-0.15, 1.2), fontsize=7, frameon=False)
    fig.suptitle("contact normals in the x-z plane, z = axial\n(density per solid angle, 1 = isotropic; "
                 "averaged over azimuth, %d-degree bins)" % ROSE_BIN_DEG, fontsize=9)
    return fig


def main(argv):
    out = None
    if "--out" in argv:
        k = argv.index("--out")
        out = argv[k + 1]
        del argv[k:k + 2]
    if len(argv) != 1:
        sys.exit("usage: plot_micro.py RUN [--out DIR]")
    run = argv[0]
    out = out or os.path.join(run, "analysis")
    os.makedirs(out, exist_ok=True)
    micro = [r for r in rows(os.path.join(run, "micro.csv")) if r["stage"] == "1"]
    if not micro:
        sys.exit("%s/micro.csv: no shear-stage rows" % run)
    save(fig13(micro), os.path.join(out, "fig13_subnetworks.png"))

    summary_path = os.path.join(run, "analysis", "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            cs = json.load(f).get("critical_state", {})
        if cs.get("snapshots", 0) > 0:
            save(fig14(cs), os.path.join(out, "fig14_critical.png"))

    save(fig15(micro), os.path.join(out, "fig15_friction.png"))
    save(fig17(micro), os.path.join(out, "fig17_anisotropy.png"))

    contacts_dir = os.path.join(run, "contacts")
    snaps = sorted(f for f in os.listdir(contacts_dir) if f.endswith(".csv")) if os.path.isdir(contacts_dir) else []
    if snaps:
        save(fig16(os.path.join(contacts_dir, snaps[-1])), os.path.join(out, "fig16_force_chains.png"), tight=False)

    normals_path = os.path.join(run, "analysis", "normals.csv")
    if os.path.exists(normals_path):
        save(rose(rows(normals_path)), os.path.join(out, "rose_normals.png"))


if __name__ == "__main__":
    main(sys.argv[1:])
