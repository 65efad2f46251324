"""What the figure scripts draw: scripts/plot_micro.py (fig13, fig16, rose),
scripts/plot_triaxial.py (fig9) and scripts/plot_study.py (fig1a), on small synthetic tables in the
formats the C++ writers produce (docs/micro.md, docs/triaxial.md, docs/study.md).

Each test runs a script's main() as its command line does, records every Figure it saves (by the
output file's name) and asserts on the artists drawn, not on pixels. Needs only numpy and
matplotlib (Debian python3-matplotlib; skipped where absent), not the lsgrain module:

    /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python/test_plots.py

LSGRAIN_PLOT_SCRIPTS=DIR runs the same assertions against the scripts in DIR instead of the
repository's scripts/ (e.g. the scripts before a change, from git show HEAD:scripts/...).
"""
import csv
import importlib.util
import json
import math
import os
import re
import uuid
from pathlib import Path

import pytest

np = pytest.importorskip("numpy")
matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.figure  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

SCRIPTS = Path(os.environ.get("LSGRAIN_PLOT_SCRIPTS", Path(__file__).resolve().parents[2] / "scripts"))
GROUPS = ["0_10", "10_20", "20_30", "30_40", "40_50", "50_60", "60_70", "70_80"]
EPS1_NAMES = ("ε1", "eps1", "\\varepsilon_1")
# The columns renamed when the two stresses were told apart (docs/micro.md "Two stresses"): runs
# written before still plot.
BEFORE_RENAME = {"p_bodies_Pa": "p_Pa", "q_bodies_Pa": "q_Pa", "q_over_p_bodies": "q_over_p",
                 "p_with_walls_Pa": "p_Pa", "q_with_walls_Pa": "q_Pa", "q_over_p_with_walls": "q_over_p"}
RENAMED = True  # the tables' default names: the current writers'


def script(name):
    """The script imported by path, as a fresh module."""
    spec = importlib.util.spec_from_file_location("%s_%s" % (name, uuid.uuid4().hex), SCRIPTS / (name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture
def saved(monkeypatch):
    """{file name: Figure} of every figure saved (the scripts write NAME.png.tmp.png, then rename)."""
    figs = {}
    original = matplotlib.figure.Figure.savefig

    def record(self, fname, *args, **kwargs):
        name = os.path.basename(str(fname))
        figs[name[:-len(".tmp.png")] if name.endswith(".tmp.png") else name] = self
        return original(self, fname, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    yield figs
    plt.close("all")


def write_csv(path, header, rows, renamed=True):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header if renamed else [BEFORE_RENAME.get(k, k) for k in header])
        w.writerows(rows)


def texts(fig):
    """Every title, suptitle, axis label and legend text of the figure."""
    fig.canvas.draw()
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        out += [ax.get_title(loc) for loc in ("left", "center", "right")] + [ax.get_xlabel(), ax.get_ylabel()]
        leg = ax.get_legend()
        if leg is not None:
            out += [leg.get_title().get_text()] + [t.get_text() for t in leg.get_texts()]
    return [t for t in out if t]


# ---------------------------------------------------------------- a triaxial run's micro tables

MICRO_HEADER = (["time_s", "step", "stage", "eps1", "contacts", "p_bodies_Pa", "q_bodies_Pa", "q_over_p_bodies", "eq10_sum",
                 "eq10_binned"] +
                [k + g for g in GROUPS + ["above_80"] for k in ("qp_", "w_", "branches_")] +
                ["I_m", "mean_ft_over_fn", "sliding_fraction", "mean_fn_N", "a_c", "a_n", "a_t", "a_cf", "a_s",
                 "anisotropy_sum", "abar_c", "abar_n", "abar_t", "abar_l"])  # micro/micro_measures.cpp
CONTACTS_HEADER = ["a", "b", "sliding", "x_m", "y_m", "z_m", "nx", "ny", "nz", "fnx_N", "fny_N", "fnz_N", "ftx_N", "fty_N",
                   "ftz_N", "branchx_m", "branchy_m", "branchz_m", "rax_m", "ray_m", "raz_m", "rbx_m", "rby_m", "rbz_m"]
NORMALS_HEADER = ["step", "stage", "eps1", "cos_theta_from", "cos_theta_to", "azimuth_from_deg", "azimuth_to_deg", "density"]
SPIKES = (-540.0, 260.0)  # q^j/p^j of the group with ~0 weight (70-80 deg)


def micro_rows():
    """Shear rows: the 70-80 group carries ~0 (w 1e-4) and its ratio spikes; 60-70 carries 2 % up to
    eps1 = 0.2 and 0.4 % after; the others carry the rest with ratios in 0.5..1.6."""
    out = []
    for i in range(41):
        e1 = 0.5 * i / 40
        w = {"70_80": 1e-4, "60_70": 0.02 if e1 <= 0.2 else 0.004}
        rest = 1 - sum(w.values())
        share = [0.12, 0.24, 0.27, 0.21, 0.1, 0.06]
        for g, s in zip(GROUPS[:6], share):
            w[g] = rest * s / sum(share)
        qp = {g: 1.5 - 0.15 * k + 0.1 * math.sin(8 * e1 + k) for k, g in enumerate(GROUPS[:7])}
        qp["70_80"] = SPIKES[i % 2]
        total = sum(qp[g] * w[g] for g in GROUPS[:7])
        row = {"time_s": 0.01 * i, "step": 1000 * (i + 1), "stage": 1, "eps1": e1, "contacts": 120, "p_bodies_Pa": 1e5,
               "q_bodies_Pa": 1e5 * total, "q_over_p_bodies": total, "eq10_sum": total, "eq10_binned": total,
               "I_m": 0.3, "mean_ft_over_fn": 0.35, "sliding_fraction": 0.2, "mean_fn_N": 50, "a_c": 0.3, "a_n": 0.5,
               "a_t": 0.3, "a_cf": 0.1, "a_s": -0.2, "anisotropy_sum": 1.0, "abar_c": 0.3, "abar_n": 0.5, "abar_t": 0.3,
               "abar_l": 0.1}
        for g in GROUPS:
            row.update({"qp_" + g: qp[g], "w_" + g: w[g], "branches_" + g: 10})
        row.update({"qp_above_80": 0, "w_above_80": 0, "branches_above_80": 0})
        out.append(row)
    compression = dict(out[0], stage=0, step=0, eps1=0)
    return [compression] + out


def contacts_rows(lx, lz, n=80, seed=3):
    """Body contacts inside a box lx x 0.1 x lz (m), each with two centroid -> contact vectors, and a wall contact."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        p = rng.uniform([0.02, 0.02, 0.02], [lx - 0.02, 0.08, lz - 0.02])
        nrm = rng.normal(size=3)
        nrm /= np.linalg.norm(nrm)
        fn = nrm * rng.uniform(5, 150)
        ra, rb = 0.012 * nrm, -0.012 * nrm
        out.append([k, k + 1, 0, *p, *nrm, *fn, 0, 0, 0, *(ra - rb), *ra, *rb])
    out.append([0, -5, 0, 0.05, 0.05, lz, 0, 0, -1, 0, 0, -300, 0, 0, 0, 0, 0, 0, 0, 0, 0.01, 0, 0, 0])  # top wall
    return out


def band_density(c):
    """The synthetic contact-normal density of the band of centre cos(theta) c (more normals near the axis)."""
    return 0.6 + 0.8 * c


def normals_rows():
    out = []
    for step, stage, eps1 in ((500, 0, 0.0), (1000, 1, 0.0), (41000, 1, 0.5)):
        for i in range(9):
            for j in range(12):
                d = band_density((i + 0.5) / 9) * (1 + (0.5 if stage == 1 and eps1 > 0 else 0) * (i / 8 - 0.5))
                out.append([step, stage, eps1, i / 9, (i + 1) / 9, 30 * j, 30 * (j + 1), d * (1 + 0.1 * math.cos(math.radians(30 * j)))])
    return out


def make_run(tmp_path, lx=0.3, lz=0.08, eps1=0.42, renamed=RENAMED):
    run = tmp_path / "A00.0"
    rows = micro_rows()
    write_csv(run / "micro.csv", MICRO_HEADER, [[r[k] for k in MICRO_HEADER] for r in rows], renamed)
    snap = run / "contacts" / "contacts_0000041000.csv"
    write_csv(snap, CONTACTS_HEADER, contacts_rows(lx, lz))
    body = snap.read_text()
    snap.write_text("# time_s=0.41 step=41000 stage=1 eps1=%.17g box_m=%g 0.1 %g bodies=81\n" % (eps1, lx, lz) + body)
    write_csv(run / "analysis" / "normals.csv", NORMALS_HEADER, normals_rows())
    cs = {"snapshots": 3, ("q_over_p_bodies" if renamed else "q_over_p"): 1.1}
    for g, r in zip(GROUPS, [rows[-1]] * 8):
        cs.update({"qp_" + g: r["qp_" + g], "w_" + g: r["w_" + g]})
    (run / "analysis" / "summary.json").write_text(json.dumps({"run": str(run), "snapshots": 3, "critical_state": cs}))
    return run


def run_micro(tmp_path, saved, **kw):
    """plot_micro.py RUN --out DIR on make_run's tables; the figures saved."""
    run = make_run(tmp_path, **kw)
    script("plot_micro").main([str(run), "--out", str(tmp_path / "figs")])
    for name in ("fig13_subnetworks.png", "fig16_force_chains.png", "rose_normals.png"):
        assert (tmp_path / "figs" / name).is_file(), name
    return saved


def test_fig13_masks_groups_under_one_percent_weight(tmp_path, saved):
    fig = run_micro(tmp_path, saved)["fig13_subnetworks.png"]
    fig.canvas.draw()
    ratio = [ax for ax in fig.axes if "q^j/p^j" in ax.get_ylabel()]
    assert len(ratio) == 1, [ax.get_ylabel() for ax in fig.axes]
    a = ratio[0]
    rows = micro_rows()[1:]
    kept = [r["qp_" + g] for r in rows for g in GROUPS if r["w_" + g] >= 0.01] + [r["q_over_p_bodies"] for r in rows]
    lo, hi = min(kept), max(kept)
    span = hi - lo
    y0, y1 = a.get_ylim()
    assert lo - 0.5 * span <= y0 <= lo and hi <= y1 <= hi + 0.5 * span, \
        "q^j/p^j axis %g..%g, the groups with w >= 1 %% span %g..%g" % (y0, y1, lo, hi)
    labels = [ln.get_label() for ln in a.get_lines()]
    assert not any(lab.startswith("70-80") for lab in labels), "the ~0-weight group 70-80 deg drawn: %s" % labels
    for ln in a.get_lines():
        y = np.asarray(ln.get_ydata(), float)
        assert not np.any(np.isin(y, SPIKES)), "%s draws the ratio of a group under 1 %% weight" % ln.get_label()
    g6 = [ln for ln in a.get_lines() if ln.get_label().startswith("60-70")]
    assert len(g6) == 1, labels
    y = np.asarray(g6[0].get_ydata(), float)
    w = np.array([r["w_60_70"] for r in rows])
    assert np.all(np.isnan(y[w < 0.01])) and np.all(np.isfinite(y[w >= 0.01])), "60-70 deg: drawn exactly where w >= 1 %"


def test_fig16_fills_the_canvas_with_the_specimen(tmp_path, saved):
    fig = run_micro(tmp_path, saved, lx=0.3, lz=0.08, eps1=0.42)["fig16_force_chains.png"]
    fig.canvas.draw()
    main = [ax for ax in fig.axes if ax.get_xlabel().startswith("x (m)")]
    assert len(main) == 1
    a = main[0]
    bars = [ax for ax in fig.axes if ax is not a]
    assert len(bars) == 1, "one colour bar"
    box, cb = a.get_position(), bars[0].get_position()
    assert box.width * box.height > 0.5, "the x-z axes cover %.0f %% of the figure" % (100 * box.width * box.height)
    assert abs(cb.height - box.height) <= 0.1 * box.height, "colour bar %.3f high, axes %.3f" % (cb.height, box.height)
    # equal axes: the axes box in inches has the proportions of its data limits
    w_in, h_in = box.width * fig.get_figwidth(), box.height * fig.get_figheight()
    (x0, x1), (z0, z1) = a.get_xlim(), a.get_ylim()
    assert abs((z1 - z0) / (x1 - x0) / (h_in / w_in) - 1) < 0.02
    title = a.get_title() + (fig._suptitle.get_text() if fig._suptitle is not None else "")
    assert any(e in title for e in EPS1_NAMES) and "0.42" in title, title
    assert "contacts_" not in title, "the title names a file, not the state: %s" % title


def test_rose_has_equal_bars_and_names_its_plane(tmp_path, saved):
    fig = run_micro(tmp_path, saved)["rose_normals.png"]
    fig.canvas.draw()
    polar = [ax for ax in fig.axes if ax.name == "polar"]
    assert len(polar) == 2
    for a in polar:
        widths = np.array([p.get_width() for p in a.patches if isinstance(p, matplotlib.patches.Rectangle)])
        assert len(widths) >= 8
        assert np.ptp(widths) < 1e-9, "bar widths (deg) %s" % np.round(np.degrees(np.unique(widths.round(12))), 2)
        assert abs(widths.sum() - 2 * math.pi) < 1e-6, "one bar per bin around the circle, none overlapping"
        labels = [t.get_text() for t in a.get_yticklabels() if t.get_visible() and t.get_text()]
        assert not labels, "radial tick labels drawn over the bars: %s" % labels
        theta = " ".join(t.get_text() for t in a.get_xticklabels())
        assert "z" in theta and "axial" in theta and "x" in theta, "directions not named: %s" % theta
    # the bar from the vertical (first bin, inside the top equal-area band) has the top band's mean density
    a = polar[0]
    top = [p for p in a.patches if isinstance(p, matplotlib.patches.Rectangle) and abs(p.get_x()) < 1e-9]
    assert top and abs(top[0].get_height() - band_density(8.5 / 9)) < 1e-6
    t = " ".join(texts(fig))
    assert "plane" in t and "x" in t and "z = axial" in t, t


# ---------------------------------------------------------------- fig9

TIMESERIES_HEADER = ("time_s,step,stage,eps1,eps_v,void_ratio,p_with_walls_Pa,q_with_walls_Pa,q_over_p_with_walls,phi_mob_deg,"
                     "coordination,sxx_wall_Pa,"
                     "syy_wall_Pa,szz_wall_Pa,kinetic_J,inertial_number,p_bodies_Pa,q_bodies_Pa,void_ratio_core,"
                     "inertial_number_current,box_x_m,box_y_m,box_z_m,mean_overlap_m").split(",")  # triaxial_recorder.cpp


def make_triaxial_run(tmp_path, renamed=RENAMED):
    """RUN/timeseries.csv (a compression row, then shear rows whose box grows: V > V0) and RUN/summary.json."""
    run = tmp_path / "A00.0"
    rows = []
    v0 = 0.2 * 0.2 * 0.2
    for i in range(30):
        e1 = 0.02 * i
        z = 0.2 * (1 - e1)
        x = 0.2 * math.sqrt((1 + 0.3 * e1) / (1 - e1))  # the box grows: V > V0, dilation
        ev = math.log(v0 / (x * x * z))
        row = dict.fromkeys(TIMESERIES_HEADER, 0)
        row.update(time_s=0.1 * i, step=100 * i, stage=1, eps1=e1, eps_v=ev, q_over_p_with_walls=1.2 * (1 - math.exp(-20 * e1)),
                   box_x_m=x, box_y_m=x, box_z_m=z)
        rows.append([row[k] for k in TIMESERIES_HEADER])
    write_csv(run / "timeseries.csv", TIMESERIES_HEADER, [[0, 0, 0] + [0] * (len(TIMESERIES_HEADER) - 3)] + rows, renamed)
    (run / "summary.json").write_text(json.dumps({"particles": 48, "shapes": 6, "D50_m": 0.0312, "stage": "done"}))
    return run


def test_fig9_legend_says_what_the_curves_are_and_the_sign_of_dilation(tmp_path, saved):
    run = make_triaxial_run(tmp_path)
    script("plot_triaxial").main([str(run)])
    fig = saved["fig9_triaxial.png"]
    assert (run / "fig9_triaxial.png").is_file()
    fig.canvas.draw()
    entries = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    assert entries, "no legend"
    for e in entries:
        assert e.strip() and e.strip() not in ("A00.0", str(run)) and not e.startswith("_"), "legend entry %r says nothing" % e
        assert "48 particles" in e, "legend entry %r does not say which specimen the curve is" % e
    ev_axes = [ax for ax in fig.axes if "varepsilon_v" in ax.get_ylabel()]
    assert len(ev_axes) == 1
    b = ev_axes[0]
    said = " ".join([b.get_ylabel(), b.get_title()] + ([t.get_text() for t in b.get_legend().get_texts()] if b.get_legend() else []))
    assert re.search(r"negative\W+(=|is|means)?\W*dilation", said), "the eps_v axis does not say negative = dilation: %r" % said
    # ... and that is the sign drawn: the box grew (dilation) and the curve ends below zero
    y = max(b.get_lines(), key=lambda ln: len(ln.get_xdata())).get_ydata()
    assert y[-1] < 0


# ---------------------------------------------------------------- fig1a

def make_study(d, grading):
    parts = ["p%d" % k for k in range(6)]
    deq = [0.026, 0.031, 0.036, 0.042, 0.048, 0.057]
    vol = [math.pi / 6 * x ** 3 for x in deq]
    acc = np.cumsum(vol) / sum(vol) * 100
    write_csv(d / "psd.csv", ["deq_m", "volume_m3", "cumulative_passing_pct"], zip(deq, vol, acc))
    if grading:
        write_csv(d / "grading.csv", ["sieve_mm", "lower_pct", "upper_pct"],
                  [[22.4, 0, 3], [31.5, 1, 25], [40, 30, 65], [50, 70, 99], [63, 100, 100], [80, 100, 100]])
    header = ["particle", "level_pct", "mass_loss_pct", "deq_m", "volume_m3", "area_m2", "flakiness_F", "elongation_E", "zingg",
              "alpha_p_deg", "sphericity", "concave_fraction", "r_a_convex_p10_m", "r_a_convex_p50_m", "r_a_convex_p90_m"]
    edges = [1e-3 * 2 ** (k / 2) for k in range(9)]
    study, hist = [], []
    for k, p in enumerate(parts):
        for lv in (0, 10):
            study.append([p, lv, lv, deq[k], vol[k], 0.01, 0.7 + 0.02 * k, 0.6 + 0.03 * k, "blade", 20 - lv / 2 + k, 0.8, 0.1,
                          0.002, 0.004, 0.008])
            hist.append([p, lv] + list(np.full(len(edges) - 1, 1 / (len(edges) - 1))))
    write_csv(d / "study.csv", header, study)
    write_csv(d / "ra_histograms.csv", ["particle", "level_pct"] + ["r_a_%g_%g_m" % (a, b) for a, b in zip(edges, edges[1:])], hist)
    (d / "study.json").write_text(json.dumps({"r_a_bin_edges_m": edges, "rows": []}))
    (d / "settings.json").write_text(json.dumps({"resolution_voxels_per_deq": 40, "firey": {"cfl": 0.5},
                                                 "apss": {"filter_scale": 2, "spherical_parameter": 1, "projection_accuracy": 1e-4,
                                                          "max_iterations": 10, "curvature": "mean"}}))


@pytest.mark.parametrize("grading", [True, False])
def test_fig1a_ticks_are_plain_millimetres(tmp_path, saved, grading):
    make_study(tmp_path, grading)
    script("plot_study").main(str(tmp_path))
    fig = saved["fig1a_psd.png"]
    assert (tmp_path / "fig1a_psd.png").is_file()
    fig.canvas.draw()
    ax = fig.axes[0]
    assert ax.get_xscale() == "log"
    assert "(mm)" in ax.get_xlabel(), ax.get_xlabel()
    x0, x1 = ax.get_xlim()
    shown = [t.get_text() for t in ax.get_xticklabels(which="both")
             if t.get_visible() and t.get_text() and x0 <= t.get_position()[0] <= x1]
    assert len(shown) >= 3, "tick labels %s" % shown
    assert all(re.fullmatch(r"\d+(\.\d+)?", s) for s in shown), "tick labels %s are not plain millimetres" % shown
    if grading:
        assert {"31.5", "40", "50", "63"} <= set(shown), shown
    # The r_a axes (fig6_ra, ra/STEM.png) are log axes in mm too: plain numbers, not 10^-1.
    for name in ("fig6_ra.png", "p0.png"):
        for ax in saved[name].axes:
            saved[name].canvas.draw()
            x0, x1 = ax.get_xlim()
            shown = [t.get_text() for t in ax.get_xticklabels(which="both")
                     if t.get_visible() and t.get_text() and x0 <= t.get_position()[0] <= x1]
            assert "(mm)" in ax.get_xlabel() and len(shown) >= 3, (name, shown)
            assert all(re.fullmatch(r"\d+(\.\d+)?", s) for s in shown), "%s: tick labels %s" % (name, shown)


def test_runs_written_before_the_column_rename_still_plot(tmp_path, saved):
    """micro.csv, summary.json and timeseries.csv with q_over_p (the names before the rename): q/p drawn."""
    run = make_run(tmp_path / "micro", renamed=False)
    script("plot_micro").main([str(run), "--out", str(tmp_path / "figs")])
    want = [r["q_over_p_bodies"] for r in micro_rows()[1:]]
    for name in ("fig13_subnetworks.png", "fig17_anisotropy.png"):
        lines = [ln for ax in saved[name].axes for ln in ax.get_lines() if ln.get_label().startswith("q/p")]
        assert len(lines) == 1 and np.allclose(lines[0].get_ydata(), want), name
    assert "fig14_critical.png" in saved
    run = make_triaxial_run(tmp_path / "triaxial", renamed=False)
    script("plot_triaxial").main([str(run)])
    qp = saved["fig9_triaxial.png"].axes[0].get_lines()[0].get_ydata()
    assert np.isclose(max(qp), 1.2 * (1 - math.exp(-20 * 0.58)))
