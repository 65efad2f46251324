"""The Python module against the C++ library and the CLI on the same inputs (docs/python.md).

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at the built module and LSGRAIN_CLI at the
lsgrain executable; `pytest tests/python` by hand with the same two variables.
"""
import csv
import os
import subprocess
import sys
import threading
import time
import _thread
import warnings

import numpy as np
import pytest

import lsgrain

SOURCE = os.environ.get("LSGRAIN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("LSGRAIN_CLI", "lsgrain")
ASSET = os.path.join(SOURCE, "assets", "particles", "ballast_000.stl")


def cli(*args, check=True):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(r.stderr)
    return r


def cli_error(*args):
    """The CLI's one-line error message, without the 'lsgrain: error: ' prefix."""
    r = cli(*args, check=False)
    assert r.returncode == 1, r.stderr
    line = [l for l in r.stderr.splitlines() if l.startswith("lsgrain: error: ")][-1]
    return line[len("lsgrain: error: "):]


def printed(x):
    """A number as the CLI's CSV prints it (10 significant digits)."""
    return float("%.10g" % x)


def icosphere(level, radius):
    """An icosphere (unit icosahedron subdivided `level` times, projected to the sphere)."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(level):
        mid, g = {}, []

        def m(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                p = v[a] + v[b]
                v.append(p / np.linalg.norm(p))
                mid[k] = len(v) - 1
            return mid[k]

        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return lsgrain.Mesh(np.array(v) * radius, np.array(f))


def test_shape_indices_equal_the_cli_csv(tmp_path):
    out = tmp_path / "shape.csv"
    cli("shape", ASSET, "--csv", str(out))
    row = next(csv.DictReader(open(out)))
    r = lsgrain.measure_mesh_file(ASSET)
    d = r.to_dict()
    # Same code, same input: equal to the 10 digits the CSV prints.
    pairs = {"volume_m3": "volume_m3", "mass_kg": "mass_kg", "deq_m": "deq_m", "L_m": "L_m", "I_m": "I_m",
             "S_m": "S_m", "flakiness_F": "flakiness", "elongation_E": "elongation", "alpha_p_deg": "alpha_p_deg",
             "area_m2": "area_m2", "sphericity": "sphericity", "voxel_m": "voxel_size_m"}
    for col, key in pairs.items():
        assert float(row[col]) == printed(d[key]), col
    assert row["zingg"] == r.zingg
    assert [float(row["I%d_kg_m2" % i]) for i in (1, 2, 3)] == [printed(x) for x in r.principal_moments_kg_m2]


def test_apss_mean_curvature_of_a_sphere_is_2_over_r():
    R = 0.04
    k1, k2 = lsgrain.apss_curvatures(icosphere(4, R))
    err = (k1 + k2) * R / 2 - 1
    # The C++ test's tolerances (tests/test_apss.cpp): median within 1 %, every vertex within 2 %.
    assert abs(np.median(err)) < 0.01
    assert np.abs(err).max() < 0.02
    assert len(k1) == 2562 and np.all(k1 >= k2)


def test_mesh_arrays_and_a_particle_from_them():
    R = 0.02
    m, report = lsgrain.clean_mesh(icosphere(3, R))
    assert m.vertices.shape == (642, 3) and m.triangles.shape == (1280, 3)
    # The inscribed polyhedron's volume, computed here: sum over faces of det / 6.
    v, t = m.vertices, m.triangles
    vol = np.einsum("ij,ij->i", v[t[:, 0]], np.cross(v[t[:, 1]], v[t[:, 2]])).sum() / 6
    assert m.volume_m3 == pytest.approx(vol, rel=1e-12)
    assert report["volume_m3"] == pytest.approx(vol, rel=1e-12)
    g = lsgrain.make_particle(m, resolution=40, name="ball")
    rec = lsgrain.measure(g)
    assert rec.name == "ball"
    # The level set of the polyhedron holds its volume within 1 % at 40 voxels per D_eq.
    assert rec.volume_m3 == pytest.approx(vol, rel=0.01)
    # The voxel is the mesh's D_eq = (6 V / pi)^(1/3) over the resolution.
    assert g.voxel_size_m == pytest.approx((6 * vol / np.pi) ** (1 / 3) / 40, rel=1e-12)


def test_grid_arrays_and_vdb_round_trip(tmp_path):
    g = lsgrain.make_particle(ASSET, resolution=20)
    ijk, values = g.active_voxels()
    assert ijk.shape == (g.active_voxel_count, 3) and values.dtype == np.float32
    assert np.all(np.abs(values) <= g.background_m * (1 + 1e-6))  # a narrow band
    lo, hi = g.index_bbox
    dense = g.dense(lo, hi)
    assert dense.shape == tuple(h - l + 1 for l, h in zip(lo, hi))
    # Every active voxel's value sits at its place in the dense copy.
    np.testing.assert_array_equal(dense[ijk[:, 0] - lo[0], ijk[:, 1] - lo[1], ijk[:, 2] - lo[2]], values)
    path = str(tmp_path / "p.vdb")
    lsgrain.write_vdb(path, [g])
    back = lsgrain.read_vdb(path)
    assert [b.name for b in back] == ["ballast_000"]
    ijk2, values2 = back[0].active_voxels()
    np.testing.assert_array_equal(ijk2, ijk)
    np.testing.assert_array_equal(values2, values)
    assert back[0].metadata["lsgrain_resolution"] == 20


def test_firey_flow_and_abrade_to_levels_equal_the_cli(tmp_path):
    cli("abrade", ASSET, "-N", "20", "--levels", "10", "-o", str(tmp_path / "cli"))
    rows = {r["level_pct"]: r for r in csv.DictReader(open(tmp_path / "cli" / "abrasion.csv"))}
    row = rows[[k for k in rows if float(k) == 10][0]]
    g = lsgrain.make_particle(ASSET, resolution=20)
    levels = lsgrain.abrade_to_levels(g, [10])
    assert [l.target_pct for l in levels] == [0, 10]
    assert printed(levels[1].mass_loss_pct) == float(row["mass_loss_pct"])
    assert printed(levels[1].time_s) == float(row["flow_time_s"])
    assert levels[1].steps == int(row["steps"])
    assert printed(lsgrain.measure(levels[1].grid).alpha_p_deg) == float(row["alpha_p_deg"])
    # FireyFlow stepped from Python takes the same steps to the same time (abrade's tolerance 0.01 %).
    f = lsgrain.FireyFlow(g)
    f.advance_to(0.10, 1e-4)
    assert f.steps == levels[1].steps
    assert f.time_s == levels[1].time_s
    assert abs(f.mass_loss - 0.10) <= 1e-4


def test_the_gil_is_released_during_abrasion():
    g = lsgrain.make_particle(ASSET, resolution=30)
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.time()
    lsgrain.abrade_to_levels(g, [20])
    elapsed = time.time() - t0
    done.set()
    t.join()
    # Holding the GIL, the counter would not move during the call; released, it ticks about every
    # 1 ms (sleep granularity and 2 busy cores: at least a tenth of that).
    print("abrasion %.2f s, %d ticks" % (elapsed, ticks[0]))
    assert elapsed > 0.2 and ticks[0] > 0.1 * elapsed * 1000


def test_ctrl_c_stops_abrade_files_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    inputs = [os.path.join(SOURCE, "assets", "particles", "ballast_%03d.stl" % i) for i in range(3)]
    # Ctrl-C as the terminal sends it (SIGINT's flag, handled in the main thread), raised from the
    # first progress report: the batch is under way, far from its end (seconds at N = 50).
    sent = []

    def interrupt(p):
        if not sent:
            sent.append(time.time())
            _thread.interrupt_main()

    t0 = time.time()
    with pytest.raises(KeyboardInterrupt):
        lsgrain.abrade_files(inputs, str(out), levels_pct=[10, 20, 30], resolution=50, progress=interrupt)
    assert sent and time.time() - sent[0] < 5  # stopped within a few steps, not run to the end
    assert not out.exists() or not any(out.iterdir())
    # The same batch uninterrupted writes its files (so the check above could fail).
    lsgrain.abrade_files(inputs[:1], str(out), levels_pct=[10], resolution=20)
    assert (out / "abrasion.csv").exists()
    # Each level's grid carries its own D_eq: the fresh one times (1 - A)^(1/3), A the measured
    # mass loss (an independent check: D_eq of the level's measured volume, within 1 %).
    fresh, level = lsgrain.read_vdb(str(out / "ballast_000.vdb"))
    a = level.metadata["lsgrain_mass_loss_pct"] / 100
    assert level.metadata["lsgrain_deq_m"] == pytest.approx(fresh.metadata["lsgrain_deq_m"] * (1 - a) ** (1 / 3), rel=1e-12)
    assert level.metadata["lsgrain_deq_m"] == pytest.approx(lsgrain.measure(level).deq_m, rel=0.01)
    assert level.metadata["lsgrain_model_time_s"] > 0


def test_progress_callback_and_its_exception_stops_the_call():
    g = lsgrain.make_particle(ASSET, resolution=20)
    seen = []
    lsgrain.abrade_to_levels(g, [2.5, 5], progress=seen.append)
    # One convention (lsgrain.Progress): the stage, how far of the last level, the unit, a line.
    assert seen and all(p.stage == "abrasion" and p.unit == "% mass loss" and p.total == 5 for p in seen)
    assert all(0 < p.done <= 5.01 for p in seen) and [p.done for p in seen] == sorted(p.done for p in seen)
    assert "mass loss" in seen[-1].text and repr(seen[-1]).startswith("<lsgrain.Progress ")

    def boom(p):
        raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        lsgrain.abrade_to_levels(g, [30], progress=boom)
    # A stop is not an lsgrain.Error: KeyboardInterrupt's family, so `except lsgrain.Error` lets it pass.
    assert issubclass(lsgrain.Interrupted, KeyboardInterrupt) and not issubclass(lsgrain.Interrupted, lsgrain.Error)


def test_bad_input_raises_lsgrain_error_with_the_cli_message(tmp_path):
    missing = str(tmp_path / "missing.stl")
    with pytest.raises(lsgrain.Error) as e:
        lsgrain.measure_mesh_file(missing)
    assert str(e.value) == cli_error("shape", missing)
    assert isinstance(e.value, RuntimeError)
    with pytest.raises(lsgrain.Error) as e:
        lsgrain.abrade_to_levels(lsgrain.make_particle(ASSET, resolution=20), [150])
    assert str(e.value) == cli_error("abrade", ASSET, "--levels", "150", "-o", str(tmp_path / "x"))
    with pytest.raises(lsgrain.Error, match="not finite"):
        lsgrain.Mesh(np.array([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]]), np.array([[0, 1, 2]]))
    with pytest.raises(lsgrain.Error, match="names vertex 7"):
        lsgrain.Mesh(np.zeros((3, 3)), np.array([[0, 1, 7]]))


def test_warnings_go_to_python_warnings():
    soup = icosphere(2, 0.02)
    flipped = lsgrain.Mesh(soup.vertices, soup.triangles[:, ::-1].copy())
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        m, report = lsgrain.clean_mesh(flipped, name="flipped")
    assert report["inside_out_flipped"]
    assert any("flipped" in str(x.message) for x in w)
    assert m.volume_m3 > 0


def test_quickstart_example_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, os.path.join(SOURCE, "docs", "examples", "quickstart.py"), str(tmp_path)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    png = tmp_path / "alpha_p_vs_mass_loss.png"
    assert png.exists() and png.stat().st_size > 10000


def tiny_triaxial_config(tmp_path, axial_strain=0.1):
    shapes = [os.path.join(SOURCE, "assets", "particles", "ballast_%03d.stl" % i) for i in (0, 1)]
    text = ('[shapes]\nfiles = [%s]\ncopies = 4\nnodes = 300\nresolution = 20\n' % ", ".join('"%s"' % s for s in shapes) +
            '[contact]\nmode = "deepest"\nkn = 4e6\nks = 4e6\nrestitution = 0.5\nfriction = 0.5\n'
            '[specimen]\nsolid_fraction = 0.04\nseed = 1\n'
            '[isotropic]\nstress = 1e5\ntolerance = 0.02\nkinetic_ratio = 1e-8\nmax_steps = 400000\n'
            '[shear]\nstrain_rate = 0.2\naxial_strain = %g\n[servo]\nalpha = 0.05\nmax_speed = 0.2\n'
            '[integration]\ntime_step_factor = 0.2\nlocal_damping = 0.3\ndensity_scaling = 100.0\n'
            '[output]\nevery = 500\ncheckpoint_every = 2000\ncontacts_every = 2000\n' % axial_strain)
    path = tmp_path / "tiny.toml"
    path.write_text(text)
    return str(path)


def test_a_triaxial_run_from_python_writes_what_the_cli_writes(tmp_path):
    config = tiny_triaxial_config(tmp_path)
    cli("triaxial", config, "--out", str(tmp_path / "cli"))
    seen = []
    r = lsgrain.triaxial(config, str(tmp_path / "py"), progress=seen.append)
    stages = [p.stage for p in seen]
    assert r.stage == 2 and r.particles == 8 and "shear" in stages
    assert stages.index("shear") > max(i for i, s in enumerate(stages) if s != "shear")  # compression, then shear
    shear = [p for p in seen if p.stage == "shear"]
    assert all(p.unit == "% axial strain" and p.total == pytest.approx(100 * 0.1) for p in shear)
    compared = 0
    for root, _, files in os.walk(tmp_path / "cli"):
        for f in files:
            if f == "checkpoint.bin":  # holds struct padding bytes (raw Body/RunState records): not compared
                continue
            compared += 1
            a = os.path.join(root, f)
            b = a.replace(str(tmp_path / "cli"), str(tmp_path / "py"))
            assert open(a, "rb").read() == open(b, "rb").read(), a  # same engine, same bytes
    assert compared >= 8  # timeseries, micro, summary, contacts, vtk
    summary = __import__("json").load(open(tmp_path / "py" / "summary.json"))
    assert "shapes" in summary.pop("config")  # summary.json also holds the effective config; the rest is the result
    assert r.to_dict() == summary
    ts = lsgrain.read_timeseries(str(tmp_path / "py"))
    assert ts["eps1"][-1] >= 0.1 and len(ts["eps1"]) == len(ts["q_over_p_with_walls"]) > 3
    # The result's e0 is the void ratio of the row that ended compression (stage 0 -> 1).
    assert r.e0 == pytest.approx(ts["void_ratio"][np.argmax(ts["stage"] >= 1) - 1], rel=1e-5)
    a = lsgrain.analyze(str(tmp_path / "py"), vtk=False)
    assert a["snapshots"] >= 2 and os.path.exists(os.path.join(a["out"], "summary.json"))


def test_study_shapes_and_study_particle_equal_the_cli(tmp_path):
    inputs = [os.path.join(SOURCE, "assets", "particles", "ballast_%03d.stl" % i) for i in (0, 1)]
    cli("study", "shapes", *inputs, "--levels", "10", "-N", "20", "-o", str(tmp_path / "cli"))
    studied = lsgrain.study_shapes(inputs, str(tmp_path / "py"), levels_pct=[10], resolution=20)
    assert studied == inputs
    for f in ("study.csv", "study.json", "ra_histograms.csv", "psd.csv", "settings.json"):
        assert (tmp_path / "cli" / f).read_bytes() == (tmp_path / "py" / f).read_bytes(), f
    levels = lsgrain.study_particle(lsgrain.make_particle(inputs[0], resolution=20), [10])
    row = [r for r in csv.DictReader(open(tmp_path / "cli" / "study.csv")) if r["particle"] == "ballast_000"][-1]
    assert printed(levels[1].mass_loss_pct) == float(row["mass_loss_pct"])
    assert printed(levels[1].shape.alpha_p_deg) == float(row["alpha_p_deg"])
    assert len(levels[1].curvature) == len(levels[1].surface.vertices)
    assert len(levels[1].ra_histogram) == len(lsgrain.ra_bin_edges_m()) - 1


def test_measure_files_equals_the_cli_rows_and_skips_bad_ones(tmp_path):
    inputs = [os.path.join(SOURCE, "assets", "particles", "ballast_%03d.stl" % i) for i in (0, 1, 2)]
    out = tmp_path / "shape.csv"
    cli("shape", *inputs, "-N", "20", "--csv", str(out))
    rows = list(csv.DictReader(open(out)))
    recs = lsgrain.measure_files(inputs, resolution=20)
    assert [r.name for r in recs] == [row["name"] for row in rows]
    for r, row in zip(recs, rows):
        assert printed(r.alpha_p_deg) == float(row["alpha_p_deg"]) and printed(r.volume_m3) == float(row["volume_m3"])
    bad = tmp_path / "bad.stl"
    bad.write_text("solid x\nendsolid x\n")
    with pytest.raises(lsgrain.Error, match="bad.stl"):
        lsgrain.measure_files(inputs[:1] + [str(bad)], resolution=20)
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        recs = lsgrain.measure_files(inputs[:1] + [str(bad)], resolution=20, skip_bad=True)
    assert [r.name for r in recs] == ["ballast_000"]
    assert any("skipped" in str(x.message) and "bad.stl" in str(x.message) for x in w)


def test_study_triaxial_returns_its_levels_table(tmp_path):
    config = tiny_triaxial_config(tmp_path, axial_strain=0.45)
    with open(config, "a") as f:
        f.write("[study]\nlevels = [0, 20]\n")
    rows = lsgrain.study_triaxial(config, str(tmp_path / "study"))
    table = __import__("json").load(open(tmp_path / "study" / "levels.json"))
    assert [r["level_pct"] for r in rows] == [0, 20]
    for r, t in zip(rows, table):
        for k, v in t.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                assert r[k] == pytest.approx(v, rel=1e-12, nan_ok=True), k
    assert rows[1]["mass_loss_pct"] == pytest.approx(20, abs=0.011)


def test_a_triaxial_config_as_a_dict_runs_as_its_toml(tmp_path):
    import tomllib
    path = tiny_triaxial_config(tmp_path)
    config = tomllib.loads(open(path).read())
    a = lsgrain.triaxial(path, str(tmp_path / "toml"))
    b = lsgrain.triaxial(config, str(tmp_path / "dict"))
    assert a.to_dict() == b.to_dict()
    assert (tmp_path / "toml" / "timeseries.csv").read_bytes() == (tmp_path / "dict" / "timeseries.csv").read_bytes()
    config["contact"]["kn"] = -1.0
    with pytest.raises(lsgrain.Error, match="<config dict>: contact.kn: must lie in"):
        lsgrain.triaxial(config, str(tmp_path / "bad"))
    config["contact"]["kn"] = {"x": 1}
    with pytest.raises(lsgrain.Error, match="nest one level deep"):
        lsgrain.triaxial(config, str(tmp_path / "bad"))
    assert not (tmp_path / "bad").exists()


def run_isolated(code, timeout=60):
    """`code` in a fresh interpreter (the same module): a call that hangs fails after `timeout`
    seconds (the child is killed) instead of blocking the suite."""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_a_fifo_given_as_a_file_is_refused_before_it_is_opened(tmp_path):
    for name in ("pipe.stl", "pipe.vdb", "pipe.toml"):
        os.mkfifo(tmp_path / name)
    out = run_isolated(f"""
import lsgrain
d = {str(tmp_path)!r}
calls = [("load_mesh", lambda: lsgrain.load_mesh(d + "/pipe.stl")),
         ("make_particle", lambda: lsgrain.make_particle(d + "/pipe.stl")),
         ("read_vdb", lambda: lsgrain.read_vdb(d + "/pipe.vdb")),
         ("triaxial", lambda: lsgrain.triaxial(d + "/pipe.toml", d + "/run"))]
for name, call in calls:
    try:
        call()
        print(name, "returned")
    except lsgrain.Error as e:
        print(name, e)
""", timeout=60)
    lines = out.splitlines()
    assert len(lines) == 4, out
    assert all("is a FIFO (named pipe), not a regular file" in l for l in lines), out


def test_apss_on_coincident_points_raises_instead_of_looping():
    out = run_isolated("""
import numpy as np, lsgrain
m = lsgrain.Mesh(np.tile([0.1, 0.2, 0.3], (20, 1)), np.arange(18).reshape(6, 3))
try:
    lsgrain.apss_curvatures(m)
    print("returned")
except lsgrain.Error as e:
    print(e)
""", timeout=60)
    assert "20 vertices lie at one point" in out, out


def test_ctrl_c_stops_apss_curvatures():
    m = icosphere(6, 0.04)  # 40962 vertices
    t0 = time.time()
    lsgrain.apss_curvatures(m)
    full = time.time() - t0
    # Ctrl-C as the terminal sends it (the main thread's SIGINT flag), a tenth into the work.
    timer = threading.Timer(0.1 * full, _thread.interrupt_main)
    t0 = time.time()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        lsgrain.apss_curvatures(m)
    stopped = time.time() - t0
    timer.join()
    print("APSS %.2f s in full, stopped after %.2f s" % (full, stopped))
    # Stopped at the next block of 256 vertices (and the 50 ms poll), not run to the end.
    assert stopped < 0.5 * full


def test_firey_flow_refuses_steps_and_targets_that_make_no_sense():
    f = lsgrain.FireyFlow(lsgrain.make_particle(ASSET, resolution=20))
    for dt in (-1.0, float("nan"), 0.0):
        with pytest.raises(lsgrain.Error, match="must be positive"):
            f.step(dt)
    assert f.time_s == 0 and f.steps == 0 and f.mass_loss == pytest.approx(0, abs=1e-12)
    f.advance_to(0.02)
    with pytest.raises(lsgrain.Error, match="below the flow's present"):
        f.advance_to(0.01)
    with pytest.raises(lsgrain.Error, match="tolerance"):
        f.advance_to(0.05, float("nan"))
    assert f.mass_loss == pytest.approx(0.02, abs=1e-4)


def test_to_mesh_refuses_an_iso_value_outside_the_band():
    g = lsgrain.make_particle(ASSET, resolution=20)
    for iso in (float("nan"), 1e6, -2 * g.background_m):
        with pytest.raises(lsgrain.Error, match="outside its narrow band"):
            g.to_mesh(iso_m=iso)
    assert g.to_mesh(iso_m=0.5 * g.background_m).triangles.shape[0] > 0


def test_paths_with_a_nul_byte_are_refused(tmp_path):
    # Cut at the NUL, each would read (or write) the shorter, existing path.
    for call, arg in [(lambda p: lsgrain.load_mesh(p), "path"), (lambda p: lsgrain.measure_mesh_file(p), "source"),
                      (lambda p: lsgrain.make_particle(p), "source"),
                      (lambda p: lsgrain.abrade_files([p], str(tmp_path / "out")), "inputs"),
                      (lambda p: lsgrain.measure_files([p]), "inputs")]:
        with pytest.raises(ValueError, match=arg + ": path holds a NUL byte"):
            call(ASSET + "\0.txt")
    g = lsgrain.make_particle(ASSET, resolution=20)
    lsgrain.write_vdb(str(tmp_path / "g.vdb"), [g])
    with pytest.raises(ValueError, match="path: path holds a NUL byte"):
        lsgrain.read_vdb(str(tmp_path / "g.vdb") + "\0x")
    with pytest.raises(ValueError, match="path: path holds a NUL byte"):
        lsgrain.write_vdb(str(tmp_path / "h.vdb") + "\0x", [g])
    with pytest.raises(ValueError, match="out_dir: path holds a NUL byte"):
        lsgrain.abrade_files([ASSET], str(tmp_path / "out") + "\0x")
    assert not (tmp_path / "h.vdb").exists() and not (tmp_path / "out").exists()


def test_complex_and_non_numeric_arrays_are_refused():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    with pytest.raises(ValueError, match="vertices: complex"):
        lsgrain.Mesh(v + 1j, t)
    with pytest.raises(ValueError, match="triangles: complex"):
        lsgrain.Mesh(v, t + 0j)
    with pytest.raises(ValueError, match="whole numbers"):
        lsgrain.Mesh(v, t + 0.5)
    with pytest.raises(TypeError, match="vertices: expected a numeric array"):
        lsgrain.Mesh(v.astype(str), t)
    # Lists and whole-valued float indices are still arrays of numbers.
    assert lsgrain.Mesh(v.tolist(), t.astype(float)).triangles.tolist() == t.tolist()


def test_triaxial_config_of_the_wrong_type_names_the_argument(tmp_path):
    with pytest.raises(TypeError, match="config must be a TOML path .* not NoneType"):
        lsgrain.triaxial(None, str(tmp_path / "run"))
    with pytest.raises(TypeError, match="not int"):
        lsgrain.triaxial(3, str(tmp_path / "run"))
    # A pathlib.Path is a path.
    with pytest.raises(lsgrain.Error, match="nowhere.toml: no such file"):
        lsgrain.triaxial(tmp_path / "nowhere.toml", str(tmp_path / "run"))


def test_read_vdb_widens_a_three_voxel_band_with_a_warning(tmp_path):
    thin = lsgrain.make_particle(ASSET, resolution=20, half_width_voxels=3)
    lsgrain.write_vdb(str(tmp_path / "thin.vdb"), [thin])
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        g, = lsgrain.read_vdb(str(tmp_path / "thin.vdb"))
    assert [str(x.message) for x in w if "widened" in str(x.message)] == [
        str(tmp_path / "thin.vdb") + ": grid 'ballast_000': narrow band of 3 voxels widened to 5 voxels each side "
        "(the band the abrasion flow needs)"]
    assert g.background_m == pytest.approx(5 * g.voxel_size_m, rel=1e-6)
    # The surface and the mass do not move: the old band is kept (mass integral within 2.5 voxels).
    assert lsgrain.measure(g).volume_m3 == pytest.approx(lsgrain.measure(thin).volume_m3, rel=1e-9)
    lsgrain.FireyFlow(g).advance_to(0.02)  # the flow accepts it (the 3-voxel grid it refuses)
    with pytest.raises(lsgrain.Error, match="narrow band too thin"):
        lsgrain.FireyFlow(thin)
