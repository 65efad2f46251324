#!/usr/bin/python3
"""Figures and report of a triaxial study (lsgrain study triaxial CONFIG --out DIR), from its tables only.

    /usr/bin/python3 scripts/plot_study_triaxial.py DIR [--dump drawn.json]

Reads DIR/levels.csv, DIR/study.json and, per level, DIR/A20.0/timeseries.csv and A20.0/micro.csv
(or A20.0/analysis/micro_snapshots.csv where micro.csv is absent). Writes to DIR, one curve or
point per abrasion level A_l (paper section 5):
  fig9_study.png   q/p and eps_v = ln(V0/V) (negative = dilation) against eps1, shear stage
  fig10_study.png  (a) phi_p, phi_c and (b) e0, e_c against A_l
  fig11_study.png  phi_c against alpha_p (error bars: the s.d. of alpha_p), least-squares line, R^2
  fig13_study.png  q^j/p^j and w^j of the alpha_c groups against eps1, fresh and 20 % specimens
                   (the ratio of the sums of q^j and p^j over eps1 +- 1 %: a small p^j does not spike)
  fig14_study.png  (q^j/p^j)_c and w^j_c per alpha_c group (groups under 1 % weight not drawn)
  fig15_study.png  (a) I_m against eps1; (b) I_m,c against alpha_p with the paper's end points
  fig17_study.png  (a) (q/p)_c (body contacts) against the Eq. 11 sum; (b) a_*,c against alpha_p
  report.md        the settings, the table, the REV and rigidity statements, links to the figures
--dump FILE writes, per figure, its PNG path, pixel size and the legend labels drawn (JSON).
Debian python3-matplotlib, python3-numpy; the helpers of plot_micro.py and plot_triaxial.py.
"""
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_micro  # noqa: E402  (first: it sets the Agg backend)
import plot_triaxial  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_micro import GROUPS, rows  # noqa: E402
from eq10_split import eq10_split  # noqa: E402

MIN_W = 0.01  # a group carrying under 1 % of p has a meaningless ratio (p^j ~ 0): not drawn
PAPER_REV = 15  # the paper's specimens: at least 15 D_max wide (section 4.2)
PAPER_IM = (0.29, 0.42)  # I_m,c for weakly interlocked spheres (alpha_p = 0) and fresh ballast (section 5.3)
MID = [5 + 10 * k for k in range(len(GROUPS))]  # group centres, deg
EPS1 = "axial strain $\\varepsilon_1$ (%)"
ALPHA_P = "rotational resistance angle $\\alpha_p$ (deg)"
ALPHA_C = "contact deviation angle $\\alpha_c$ (deg, group centre)"
MARKERS = "osD^vP*Xh<>p"
WINDOW = 1.0  # half-width (% of eps1) of the moving window of the curves from micro.csv (Figs. 13, 15a)


def name(pct):
    """The level's run folder, as lsgrain names it (levelName: A%04.1f)."""
    return "A%04.1f" % pct


def run_name(d, pct):
    """The run whose curves stand for the level: its folder, or with study.seeds its first seed's (A20.0/seed_1)."""
    level = os.path.join(d, name(pct))
    seeds = sorted((int(e[5:]), e) for e in os.listdir(level) if e.startswith("seed_") and e[5:].isdigit()) if os.path.isdir(level) else []
    return name(pct) + "/" + seeds[0][1] if seeds else name(pct)


# Student's t(0.975, df), df = 1..30 (the same table as lib/lsgrain/study/seed_statistics.cpp)
T975 = [12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139, 2.200985, 2.178813,
        2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899,
        2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272]


def t975(df):
    if df <= 30:
        return T975[df - 1]
    z = 1.959963985  # Cornish-Fisher beyond the table (error < 1e-4)
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df)


def ci(lv, key):
    """The 95 % half-width of a level's mean over its seeds (levels.csv with study.seeds), else None."""
    return float(lv[key + "_ci95"]) if key + "_ci95" in lv else None


def level_label(pct):
    return "$A_l$ = %g %%" % pct


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        sys.exit("%s: not a PNG" % path)
    return struct.unpack(">II", head[16:24])


class Figures:
    """Saves each figure (plot_micro.save) and records what it drew for --dump."""

    def __init__(self, d, levels):
        self.d, self.drawn = d, {}
        self.levels = [{"level_pct": lv["level_pct"], "name": name(lv["level_pct"]), "label": level_label(lv["level_pct"])}
                       for lv in levels]

    def save(self, fig, stem, per_level=True, **extra):
        labels = []
        for ax in fig.axes:
            leg = ax.get_legend()
            if leg is not None:
                labels += [t.get_text() for t in leg.get_texts()]
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        path = os.path.join(self.d, stem + ".png")
        plot_micro.save(fig, path)
        w, h = png_size(path)
        self.drawn[stem] = dict(path=path, width_px=w, height_px=h, legend_labels=labels, titles=titles,
                                per_level=per_level, **extra)

    def dump(self, path, **extra):
        with open(path, "w") as f:
            json.dump({"dir": self.d, "levels": self.levels, "figures": self.drawn, **extra}, f, indent=1)




def load_micro(run):
    """Shear-stage micro rows: micro.csv (every output row) or the analysis snapshots."""
    for p in (os.path.join(run, "micro.csv"), os.path.join(run, "analysis", "micro_snapshots.csv")):
        if os.path.exists(p):
            m = [r for r in rows(p) if r["stage"] == "1"]
            if m:
                return m
    sys.exit("%s: no shear-stage rows in micro.csv or analysis/micro_snapshots.csv" % run)


def critical_strain(settings):
    """The eps1 (fraction) from which the critical state is averaged: study.json's "mean over eps1 >= 0.4"."""
    text = str(settings.get("critical_state", ""))
    try:
        return float(text.split(">=")[1].split()[0])
    except (IndexError, ValueError):
        return 0.4


def shade_critical(ax, settings):
    """Grey from the critical-state strain to the end of the curves drawn (%)."""
    end = max([np.nanmax(np.asarray(ln.get_xdata(), float)) for ln in ax.get_lines() if len(ln.get_xdata())] or [100])
    ax.axvspan(100 * critical_strain(settings), end, color="0.85", alpha=0.5, lw=0, zorder=0,
               label="critical state: $\\varepsilon_1 \\geq$ %g %%" % (100 * critical_strain(settings)))


def windowed(e1, num, den):
    """Ratio of the sums of num and den over eps1 +- WINDOW (%) around each row: the ratio of moving means.
    For q^j/p^j (num q^j, den p^j) a group with a small p^j in a few rows does not spike."""
    e1, num, den = np.asarray(e1), np.asarray(num, float), np.asarray(den, float)
    lo = np.searchsorted(e1, e1 - WINDOW, side="left")
    hi = np.searchsorted(e1, e1 + WINDOW, side="right")
    cn, cd = np.concatenate([[0], np.cumsum(num)]), np.concatenate([[0], np.cumsum(den)])
    sn, sd = cn[hi] - cn[lo], cd[hi] - cd[lo]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(sd != 0, sn / sd, np.nan)


def col(table, key):
    return np.array([float(r[key]) for r in table])


def masked(values, weights):
    return [v if w >= MIN_W else float("nan") for v, w in zip(values, weights)]


def fit_line(x, y):
    """Least squares y = a x + b: (a, b, R^2, 95 % half-width of a, of b), the half-widths None with
    fewer than three points (no residual degree of freedom); None with fewer than two distinct x."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 2 or np.ptp(x) == 0:
        return None
    a, b = np.polyfit(x, y, 1)
    res = y - (a * x + b)
    tot = np.sum((y - y.mean()) ** 2)
    r2 = 1 - np.sum(res ** 2) / tot if tot > 0 else 1.0
    n = len(x)
    if n < 3:
        return a, b, r2, None, None
    s2, sxx = np.sum(res ** 2) / (n - 2), np.sum((x - x.mean()) ** 2)
    t = t975(n - 2)
    return a, b, r2, t * math.sqrt(s2 / sxx), t * math.sqrt(s2 * (1.0 / n + x.mean() ** 2 / sxx))


def phi_alpha_points(d, levels):
    """(alpha_p, phi_c) per run for the fit: every seed's run with study.seeds (runs.csv), else each level; and what they are."""
    runs_csv = os.path.join(d, "runs.csv")
    if os.path.exists(runs_csv):
        rs = rows(runs_csv)
        return col(rs, "alpha_p_mean_deg"), col(rs, "phi_c_deg"), "%d runs (%d levels x seeds)" % (len(rs), len(levels))
    return col(levels, "alpha_p_mean_deg"), col(levels, "phi_c_deg"), "%d levels" % len(levels)


def fit_text(f, n):
    a, b, r2, da, db = f
    if da is None:
        return "φ_c = %.3f α_p %+.2f °, R² = %.3f%s" % (a, b, r2, " (two points: exact)" if n == 2 else "")
    return "φ_c = (%.3f ± %.3f) α_p + (%.2f ± %.2f) °, R² = %.3f (± 95 %% intervals)" % (a, da, b, db, r2)


def fig9(figs, d, levels, colour, settings):
    fig, (a, b) = plt.subplots(2, 1, figsize=(8.8, 7.5), sharex=True)
    for lv in levels:
        e1, qp, ev = plot_triaxial.load(os.path.join(d, run_name(d, lv["level_pct"])))
        c = colour[lv["level_pct"]]
        a.plot([100 * x for x in e1], qp, color=c, label=level_label(lv["level_pct"]))
        b.plot([100 * x for x in e1], [100 * x for x in ev], color=c, label=level_label(lv["level_pct"]))
    for ax in (a, b):
        shade_critical(ax, settings)
    a.set_ylabel("stress ratio q/p (-)")
    b.set_ylabel("volumetric strain $\\varepsilon_v$ = ln($V_0/V$) (%)\nnegative = dilation")
    b.axhline(0, color="0.5", lw=0.6)
    b.set_xlabel(EPS1)
    a.set_title("(a) q/p (Love-Weber stress with the wall contacts)", fontsize=10)
    b.set_title("(b) volumetric strain (negative = dilation)", fontsize=10)
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))  # one legend for both, outside the curves
    figs.save(fig, "fig9_study")


def fig10(figs, levels, colour):
    x = col(levels, "level_pct")
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2))
    for ax, keys, unit, tag in ((axs[0], (("phi_p_deg", "$\\varphi_p$"), ("phi_c_deg", "$\\varphi_c$")), "friction angle (deg)", "(a)"),
                                (axs[1], (("e0", "$e_0$"), ("e_c", "$e_c$")), "void ratio (-)", "(b)")):
        for (key, sym), fill in zip(keys, ("none", "full")):
            ax.plot(x, col(levels, key), "k-" if fill == "full" else "k--", lw=1,
                    label="%s (%s, %s markers)" % (sym, "solid" if fill == "full" else "dashed", "open" if fill == "none" else "filled"))
        for i, lv in enumerate(levels):
            c = colour[lv["level_pct"]]
            m = MARKERS[i % len(MARKERS)]
            ax.plot([lv["level_pct"]], [float(lv[keys[0][0]])], ls="none", marker=m, mfc="none", mec=c, ms=9, mew=1.5)
            ax.plot([lv["level_pct"]], [float(lv[keys[1][0]])], ls="none", marker=m, color=c, ms=9,
                    label=level_label(lv["level_pct"]))
            for key in (keys[0][0], keys[1][0]):  # with study.seeds: the 95 % interval of the mean over the seeds
                if ci(lv, key) is not None:
                    ax.errorbar([lv["level_pct"]], [float(lv[key])], yerr=[ci(lv, key)], ls="none", color=c, capsize=4, lw=1)
        ax.set_xlabel("abrasion level $A_l$ (% mass loss)" + ("\nerror bars: 95 % interval of the mean over the seeds" if ci(levels[0], keys[0][0]) is not None else ""))
        ax.set_ylabel(unit)
        ax.set_title("%s %s and %s against $A_l$" % (tag, keys[0][1], keys[1][1]), fontsize=10)
        ax.grid(alpha=0.3)
        lines = ax.get_lines()
        ax.legend(lines[:2], [ln.get_label() for ln in lines[:2]], fontsize=8)
        ax.set_xticks(x)
        ax.set_xticklabels(["%g" % v for v in x])
        pad = max(1.0, 0.05 * np.ptp(x))
        ax.set_xlim(x.min() - pad, x.max() + pad)
    axs[1].add_artist(axs[1].get_legend())  # keep the line styles' legend; the levels' beside it
    axs[1].legend([ln for ln in axs[1].get_lines()[2:] if not ln.get_label().startswith("_")],
                  [level_label(lv["level_pct"]) for lv in levels], fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    figs.save(fig, "fig10_study")


def alpha_points(ax, levels, colour, key, err=True):
    """One marker per level at its mean alpha_p (x error bar: the s.d. of alpha_p over the shapes; y: with
    study.seeds, the 95 % interval of the mean over the seeds)."""
    for i, lv in enumerate(levels):
        ax.errorbar([float(lv["alpha_p_mean_deg"])], [float(lv[key])], xerr=[float(lv["alpha_p_sd_deg"])] if err else None,
                    yerr=[ci(lv, key)] if ci(lv, key) is not None else None,
                    ls="none", marker=MARKERS[i % len(MARKERS)], ms=8, capsize=4, color=colour[lv["level_pct"]],
                    label=level_label(lv["level_pct"]))


def fig11(figs, d, levels, colour):
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    alpha_points(ax, levels, colour, "phi_c_deg")
    x, y, what = phi_alpha_points(d, levels)
    f = fit_line(x, y)
    extra = {}
    if f:
        a, b, r2, da, db = f
        xs = np.linspace(x.min() - col(levels, "alpha_p_sd_deg").max(), x.max() + col(levels, "alpha_p_sd_deg").max(), 2)
        if da is None:
            text = "$\\varphi_c$ = %.3f $\\alpha_p$ %+.2f°, $R^2$ = %.3f%s" % (a, b, r2, " (2 points: exact)" if len(x) == 2 else "")
        else:
            text = "$\\varphi_c$ = (%.3f ± %.3f) $\\alpha_p$ + (%.1f ± %.1f)°\n$R^2$ = %.3f, %s, ± 95 %%" % (a, da, b, db, r2, what)
        ax.plot(xs, a * xs + b, "k--", lw=1, label="least squares: " + text)
        extra = dict(slope=a, intercept=b, r2=r2, slope_ci95=da, intercept_ci95=db, points=len(x))
    ax.set_xlabel(ALPHA_P + "\nmean over the shapes, error bar: s.d." + ("; y: 95 % interval over the seeds" if ci(levels[0], "phi_c_deg") is not None else ""))
    ax.set_ylabel("critical friction angle $\\varphi_c$ (deg)")
    ax.set_title("$\\varphi_c$ against $\\alpha_p$", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figs.save(fig, "fig11_study", **extra)


def fig13(figs, d, levels, settings):
    pcts = [lv["level_pct"] for lv in levels]
    pair = [pcts[0]]
    if len(pcts) > 1:
        pair.append(20.0 if 20.0 in pcts else pcts[-1])
    cmap = plt.get_cmap("viridis")
    fig, axs = plt.subplots(2, len(pair), figsize=(6.2 * len(pair), 7.5), sharex=True, sharey="row", squeeze=False)
    for j, pct in enumerate(pair):
        micro = load_micro(os.path.join(d, run_name(d, pct)))
        e1 = [100 * float(r["eps1"]) for r in micro]
        p = col(micro, "p_bodies_Pa")
        a, b = axs[0][j], axs[1][j]
        for k, g in enumerate(GROUPS):
            pj = col(micro, "w_" + g) * p  # p^j = w^j p, q^j = (q^j/p^j) p^j: the window sums stresses
            w = windowed(e1, pj, p)
            if np.nanmax(w) < MIN_W:
                continue
            c = cmap(k / (len(GROUPS) - 1))
            a.plot(e1, masked(windowed(e1, col(micro, "qp_" + g) * pj, pj), w), color=c, label=plot_micro.label(g))
            b.plot(e1, w, color=c, label=plot_micro.label(g))
        a.plot(e1, windowed(e1, col(micro, "q_over_p_bodies") * p, p), "k--", label="q/p (body contacts)")
        what = "fresh" if pct == 0 else "abraded"
        if j == 1 and pct != 20.0:
            what += ", no $A_l$ = 20 % level: the highest"
        a.set_title("(%s) %s (%s)" % ("ab"[j], level_label(pct), what), fontsize=10)
        a.set_ylabel("$q^j/p^j$ (-), where $w^j \\geq$ 1 %")
        b.set_ylabel("weight $w^j = p^j/p$ (-)")
        b.set_xlabel(EPS1 + "\nmoving window $\\varepsilon_1 \\pm$ %g %% (sums of $q^j$, $p^j$)" % WINDOW)
        for ax in (a, b):
            ax.grid(alpha=0.3)
    for ax in axs.flat:
        shade_critical(ax, settings)
    # One legend for both columns, outside the data (the colours are the groups' in every panel).
    handles = {}
    for ax in axs[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    order = [plot_micro.label(g) for g in GROUPS if plot_micro.label(g) in handles] + ["q/p (body contacts)"]
    order += [k for k in handles if k.startswith("critical state")]
    axs[0][-1].legend([handles[k] for k in order], order, fontsize=8, title="$\\alpha_c$ group", title_fontsize=9,
                      loc="upper left", bbox_to_anchor=(1.02, 1.0))
    figs.save(fig, "fig13_study", per_level=False, levels_drawn=[name(p) for p in pair])


def fig14(figs, levels, colour):
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.4))
    for i, lv in enumerate(levels):
        w = [float(lv["w_%s_c" % g]) for g in GROUPS]
        kw = dict(color=colour[lv["level_pct"]], marker=MARKERS[i % len(MARKERS)], label=level_label(lv["level_pct"]))
        a.plot(MID, masked([float(lv["qp_%s_c" % g]) for g in GROUPS], w), **kw)
        b.plot(MID, masked(w, w), **kw)
    a.set_ylabel("$(q^j/p^j)_c$ (-)")
    b.set_ylabel("$w^j_c$ (-)")
    b.set_ylim(bottom=0)
    a.set_title("(a) critical-state stress ratio per $\\alpha_c$ group", fontsize=10)
    b.set_title("(b) critical-state weight per $\\alpha_c$ group", fontsize=10)
    for ax in (a, b):
        ax.set_xlabel(ALPHA_C + "\ngroups with $w^j_c$ < 1 % not drawn")
        ax.set_xticks(MID)
        ax.set_xlim(0, 80)
        ax.grid(alpha=0.3)
    b.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))  # the same markers in (a)
    figs.save(fig, "fig14_study")


def fig15(figs, d, levels, colour, settings):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11.5, 4.6))
    for lv in levels:
        micro = load_micro(os.path.join(d, run_name(d, lv["level_pct"])))
        e1, fn = [100 * float(r["eps1"]) for r in micro], col(micro, "mean_fn_N")
        c = colour[lv["level_pct"]]
        a.plot(e1, col(micro, "I_m"), color=c, lw=0.6, alpha=0.35)
        a.plot(e1, windowed(e1, col(micro, "I_m") * fn, fn), color=c, lw=1.8, label=level_label(lv["level_pct"]))
    shade_critical(a, settings)
    a.set_xlabel(EPS1 + "\nthin: every row; thick: moving window $\\varepsilon_1 \\pm$ %g %% (sums of $\\bar f_t$, $\\bar f_n$)" % WINDOW)
    a.set_ylabel("friction mobilization $I_m = \\bar f_t / \\bar f_n$ (-)")
    a.set_title("(a) $I_m$ against $\\varepsilon_1$", fontsize=10)
    alpha_points(b, levels, colour, "I_m_c")
    fresh = [lv for lv in levels if lv["level_pct"] == 0]
    b.plot([0], [PAPER_IM[0]], "ks", mfc="none", ms=9, mew=1.5, label="paper: %.2f, spheres ($\\alpha_p$ = 0)" % PAPER_IM[0])
    if fresh:
        # The paper quotes 0.42 for fresh ballast but no mean alpha_p of its fresh specimen: drawn at ours.
        xf = float(fresh[0]["alpha_p_mean_deg"])
        b.plot([xf], [PAPER_IM[1]], "kD", mfc="none", ms=9, mew=1.5,
               label="paper: %.2f, fresh ballast (at our fresh\nmean $\\alpha_p$ = %.1f°: the paper gives none)" % (PAPER_IM[1], xf))
    b.set_xlabel(ALPHA_P)
    b.set_ylabel("$I_{m,c}$ (-)")
    b.set_title("(b) critical-state $I_{m,c}$ against $\\alpha_p$", fontsize=10)
    x = col(levels, "alpha_p_mean_deg") + col(levels, "alpha_p_sd_deg")
    b.set_xlim(-2, max(x.max(), 1.0) * 1.08 + 1)  # the markers at both ends inside the axes
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    figs.save(fig, "fig15_study")


def fig17(figs, levels, colour):
    fig, (a, b) = plt.subplots(1, 2, figsize=(12.5, 4.8), gridspec_kw={"width_ratios": [1, 1.35]})
    for i, lv in enumerate(levels):
        a.plot([float(lv["eq11_sum_c"])], [float(lv["q_over_p_c_bodies"])], ls="none", marker=MARKERS[i % len(MARKERS)], ms=8,
               color=colour[lv["level_pct"]], label=level_label(lv["level_pct"]))
    v = np.concatenate([col(levels, "eq11_sum_c"), col(levels, "q_over_p_c_bodies")])
    lo, hi = min(0.0, v.min()), v.max()
    pad = 0.08 * (hi - lo or 1)
    a.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k--", lw=1, label="1:1")
    a.set_xlim(lo - pad, hi + pad)
    a.set_ylim(lo - pad, hi + pad)
    a.set_aspect("equal")
    a.set_xlabel("Eq. 11: $a_{c,c} + a_{n,c} + a_{t,c} + a_{cf,c} + a_{s,c}$ (-)")
    a.set_ylabel("$(q/p)_c$ from the stress, body contacts (-)")
    a.set_title("(a) $(q/p)_c$ against its Eq. 11 approximation", fontsize=10)
    x = col(levels, "alpha_p_mean_deg")
    order = np.argsort(x)
    handles = []
    for k, (key, sym) in enumerate((("a_c_c", "$a_{c,c}$"), ("a_n_c", "$a_{n,c}$"), ("a_t_c", "$a_{t,c}$"),
                                    ("a_cf_c", "$a_{cf,c}$"), ("a_s_c", "$a_{s,c}$"))):
        y = col(levels, key)
        handles += b.plot(x[order], y[order], color="C%d" % k, label=sym)
        for i in order:  # the level's marker, as in (a) and Figs. 11, 15b
            b.plot([x[i]], [y[i]], ls="none", marker=MARKERS[i % len(MARKERS)], ms=7, color="C%d" % k)
    for i, lv in enumerate(levels):
        handles += b.plot([], [], ls="none", marker=MARKERS[i % len(MARKERS)], ms=7, color="0.4", label=level_label(lv["level_pct"]))
    span = max(np.ptp(x), 1.0)
    b.set_xlim(x.min() - 0.06 * span, x.max() + 0.06 * span)
    b.axhline(0, color="0.5", lw=0.6)
    b.set_xlabel(ALPHA_P)
    b.set_title("(b) $a_{*,c}$ against $\\alpha_p$", fontsize=10)
    b.set_ylabel("anisotropy at the critical state (-)")
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    a.legend(fontsize=8)
    b.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    figs.save(fig, "fig17_study")


def fmt(v, digits=3):
    v = float(v)
    return "nan" if math.isnan(v) else "%.*g" % (digits, v)


def report(d, levels, settings, drawn):
    lines = ["# Triaxial study: %s" % os.path.basename(os.path.normpath(d)), "",
             "`lsgrain study triaxial`, one triaxial test per abrasion level (paper section 5). Figures and this report:",
             "`/usr/bin/python3 scripts/plot_study_triaxial.py %s`, from `levels.csv` and each level's tables." % d, "",
             "## Settings (study.json)", ""]
    for k in sorted(settings):
        v = settings[k]
        lines.append("- %s: %s" % (k, ", ".join("%s %s" % (a, json.dumps(b)) for a, b in v.items()) if isinstance(v, dict) else
                                    ", ".join("%g" % x for x in v) if isinstance(v, list) else json.dumps(v)))
    lines += ["", "## Levels", "",
              "| A_l (%) | mass loss (%) | particles | α_p (deg) | F | E | D50 (mm) | D_max (mm) | box x × y × z / D_max | e0 | e_c | φ_p (deg) | φ_c (deg) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for lv in levels:
        box = " × ".join("%.1f" % float(lv["box_%s_end_compression_over_D_max" % a]) for a in "xyz")
        lines.append("| %g | %.2f | %d | %.1f ± %.1f | %.3f ± %.3f | %.3f ± %.3f | %.1f | %.1f | %s | %s | %s | %.1f | %.1f |" % (
            float(lv["level_pct"]), float(lv["mass_loss_pct"]), int(float(lv["particles"])), float(lv["alpha_p_mean_deg"]),
            float(lv["alpha_p_sd_deg"]), float(lv["flakiness_F_mean"]), float(lv["flakiness_F_sd"]), float(lv["elongation_E_mean"]),
            float(lv["elongation_E_sd"]), 1e3 * float(lv["D50_m"]), 1e3 * float(lv["D_max_m"]), box, fmt(lv["e0"]), fmt(lv["e_c"]),
            float(lv["phi_p_deg"]), float(lv["phi_c_deg"])))
    lines += ["", "Critical state (%s): e_c, φ_c, (q/p)_c with walls and the coordination over the shear rows of "
              "timeseries.csv, the body-contact values over the contact snapshots (analysis/summary.json); ratios "
              "dimensionless, I the inertial number:" % settings.get("critical_state", "mean over eps1 >= 0.4"), "",
              "| A_l (%) | (q/p)_c with walls | (q/p)_c bodies | Eq. 11 sum | I_m,c | coordination | a_c | a_n | a_t | a_cf | a_s | max I | max I (current height) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for lv in levels:
        lines.append("| %g | %s |" % (float(lv["level_pct"]), " | ".join(fmt(lv[k]) for k in (
            "q_over_p_c_with_walls", "q_over_p_c_bodies", "eq11_sum_c", "I_m_c", "coordination_c", "a_c_c", "a_n_c", "a_t_c", "a_cf_c",
            "a_s_c", "max_inertial_number", "max_inertial_number_current_height"))))
    widths = [min(float(lv["box_x_end_compression_over_D_max"]), float(lv["box_y_end_compression_over_D_max"])) for lv in levels]
    lines += ["", "## Representative volume", "",
              "Box width at the end of compression (the smaller lateral side): %.1f–%.1f D_max over the levels, against the paper's "
              "≥ %d D_max (its REV). %s" % (min(widths), max(widths), PAPER_REV,
                                           "Below the REV: the numbers show the method and the trends between levels of "
                                           "the same specimen size, not the material's values." if min(widths) < PAPER_REV
                                           else "Every level meets the paper's REV."),
              "", "## Rigidity", "",
              "The paper's criterion: mean overlap δ̄ < 1e-3 D50 (section 4.2).", ""]
    for lv in levels:
        end, crit = float(lv["mean_overlap_over_D50_end_compression"]), float(lv["mean_overlap_over_D50_c"])
        lines.append("- %s: δ̄/D50 = %s at the end of compression (%s 1e-3), %s at the critical state (%s 1e-3): %s" % (
            name(lv["level_pct"]), fmt(end), "<" if end < 1e-3 else "≥", fmt(crit), "<" if crit < 1e-3 else "≥",
            "rigid" if float(lv["rigid"]) == 1 else "**not rigid**"))
    x, y, what = phi_alpha_points(d, levels)
    f = fit_line(x, y)
    seeded = ci(levels[0], "phi_c_deg") is not None
    lines += ["", "## Trends", ""] + (["With study.seeds: each level's values are means over %d seeds (runs.csv holds every run's row); "
                                       "± is the 95 %% interval of the mean (Student's t)." % int(float(levels[0]["seeds"])), ""] if seeded else []) + [
              "- φ_c from %s: %s °" % (" → ".join(level_label(lv["level_pct"]).replace("$", "") for lv in levels),
                                      " → ".join("%.1f" % float(lv["phi_c_deg"]) + (" ± %.1f" % ci(lv, "phi_c_deg") if seeded else "") for lv in levels)),
              "- e0: %s; e_c: %s" % (" → ".join(fmt(lv["e0"]) for lv in levels), " → ".join(fmt(lv["e_c"]) for lv in levels)),
              "- φ_c against α_p (least squares over %s): %s" % (what, fit_text(f, len(x)) if f else "needs two levels of different α_p")]
    pairs = list(zip(levels, levels[1:])) + ([(levels[0], levels[-1])] if len(levels) > 2 else [])
    splits = [eq10_split(a, b) for a, b in pairs]
    lines += ["", "## Eq. 10 split of the change in (q/p)_c", "",
              "(q/p)_c = Σ_j w_j (q^j/p^j)_c over the α_c groups (Eq. 10, body contacts); the change between two levels "
              "split exactly into the part from the weights (Σ Δw_j × the two levels' mean ratio) and the part from the "
              "ratios inside the groups (Σ the mean weight × Δ(q^j/p^j)):", "",
              "| from A_l (%) | to A_l (%) | Δ(q/p)_c | from the weights w^j | from q^j/p^j inside groups |", "|---|---|---|---|---|"]
    for sp in splits:
        lines.append("| %g | %g | %s | %s | %s |" % (sp["from"], sp["to"], fmt(sp["change"]), fmt(sp["weights"]), fmt(sp["ratios"])))
    lines += ["", "## Figures", ""]
    captions = {"fig9_study": "q/p and ε_v against ε1 (Fig. 9)", "fig10_study": "φ_p, φ_c and e0, e_c against A_l (Fig. 10)",
                "fig11_study": "φ_c against α_p, least squares and R² (Fig. 11)",
                "fig13_study": "subnetworks q^j/p^j and w^j against ε1, %s (Fig. 13)" % " and ".join(drawn["fig13_study"]["levels_drawn"]),
                "fig14_study": "(q^j/p^j)_c and w^j_c per α_c group (Fig. 14)",
                "fig15_study": "I_m against ε1 and I_m,c against α_p (Fig. 15)",
                "fig17_study": "(q/p)_c against the Eq. 11 sum and a_*,c against α_p (Fig. 17)"}
    for s in drawn:
        lines.append("- [%s.png](%s.png): %s" % (s, s, captions[s]))
    lines += ["", "Per level, an ordinary run folder (timeseries.csv, micro.csv, summary.json, analysis/)%s: %s; its own "
              "figures with `scripts/plot_triaxial.py` and `scripts/plot_micro.py`." % (
                  " (the curves of Figs. 9, 13, 14 and 15a: each level's first seed)" if seeded else "", ", ".join(
                  "[%s](%s/summary.json)" % (run_name(d, lv["level_pct"]), run_name(d, lv["level_pct"])) for lv in levels)), ""]
    path = os.path.join(d, "report.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)
    print(path)
    return splits


def main(argv):
    dump = None
    if "--dump" in argv:
        k = argv.index("--dump")
        if k + 1 >= len(argv):
            sys.exit("usage: plot_study_triaxial.py DIR [--dump drawn.json]")
        dump = argv[k + 1]
        del argv[k:k + 2]
    if len(argv) != 1:
        sys.exit("usage: plot_study_triaxial.py DIR [--dump drawn.json]")
    d = argv[0]
    table = os.path.join(d, "levels.csv")
    if not os.path.exists(table):
        sys.exit("%s: no levels.csv (is the study finished? lsgrain study triaxial CONFIG --out %s [--resume])" % (d, d))
    levels = sorted(rows(table), key=lambda r: float(r["level_pct"]))
    if not levels:
        sys.exit("%s: no rows" % table)
    for lv in levels:
        lv["level_pct"] = float(lv["level_pct"])
    with open(os.path.join(d, "study.json")) as f:
        settings = json.load(f)
    cmap = plt.get_cmap("viridis")
    colour = {lv["level_pct"]: cmap(0.9 * i / max(1, len(levels) - 1)) for i, lv in enumerate(levels)}
    figs = Figures(d, levels)
    fig9(figs, d, levels, colour, settings)
    fig10(figs, levels, colour)
    fig11(figs, d, levels, colour)
    fig13(figs, d, levels, settings)
    fig14(figs, levels, colour)
    fig15(figs, d, levels, colour, settings)
    fig17(figs, levels, colour)
    splits = report(d, levels, settings, figs.drawn)
    if dump:
        figs.dump(dump, eq10_split=splits)


if __name__ == "__main__":
    main(sys.argv[1:])
