#!/usr/bin/python3
"""A shape-set file (triaxial/shape_set.h, `[shapes] set = "FILE"`): stones scaled to a grading,
each keeping its shape.

    /usr/bin/python3 scripts/make_shape_set.py STONE... --grading CSV --out SET.csv
        [--units m|cm|mm] [--lsgrain BINARY] [--resolution N]

STONE: mesh files or folders of them. Each stone's sieve size is its intermediate axis I
(`lsgrain shape`, principal axes of inertia, in metres after --units). The grading CSV
(docs/examples/grading_en13450_a.csv: sieve_mm, lower_pct, upper_pct, percent passing by mass)
gives the target: the middle of each band, linear in log(sieve) between sieves, no mass below
the smallest sieve. The stones keep their order of size; each gets the size at which the set's
cumulative mass fraction (its own half included) meets the target curve, found by a fixed-point
iteration on the scaled masses (mass of stone k = its volume / I^3 x size^3). scale = size / I.
Writes SET.csv (temporary name, then renamed): file (relative to SET.csv's folder), scale, I_m,
target_I_m, volume_m3 after scaling; then prints the set's percent passing at each sieve beside
the band. Errors: one line naming the file, exit 1, nothing written.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from eq10_split import write_csv  # noqa: E402

MESH = (".stl", ".obj", ".ply", ".off")


def fail(msg):
    sys.exit("make_shape_set: " + msg)


def args(argv):
    o = {"units": "m", "lsgrain": None, "resolution": "30", "grading": None, "out": None}
    files = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--units", "--lsgrain", "--resolution", "--grading", "--out"):
            if i + 1 >= len(argv):
                fail("%s needs a value" % a)
            o[a[2:]] = argv[i + 1]
            i += 2
            continue
        if a.startswith("--"):
            fail("unknown option %s" % a)
        if os.path.isdir(a):
            files += sorted(os.path.join(a, e) for e in os.listdir(a) if e.lower().endswith(MESH))
        else:
            files.append(a)
        i += 1
    if not files or not o["grading"] or not o["out"]:
        fail("usage: make_shape_set.py STONE... --grading CSV --out SET.csv [--units m|cm|mm] [--lsgrain BINARY]")
    if o["units"] not in ("m", "cm", "mm"):
        fail("--units: m, cm or mm, got %s" % o["units"])
    for f in files:
        if not os.path.isfile(f):
            fail("%s: no such stone" % f)
    if o["lsgrain"] is None:
        here = os.path.dirname(os.path.abspath(__file__))
        o["lsgrain"] = os.path.join(here, "..", "build", "apps", "lsgrain", "lsgrain")
    return files, o


def grading(path):
    """(sieve sizes m, target passing fractions), increasing; the band's middle."""
    try:
        with open(path) as f:
            rows = [(float(r["sieve_mm"]) * 1e-3, 0.5 * (float(r["lower_pct"]) + float(r["upper_pct"])) / 100) for r in csv.DictReader(f)]
    except (OSError, KeyError, ValueError) as e:
        fail("%s: %s (expected the columns sieve_mm, lower_pct, upper_pct)" % (path, e))
    rows.sort()
    if len(rows) < 2 or any(not (0 <= p <= 1) for _, p in rows) or any(b[1] < a[1] for a, b in zip(rows, rows[1:])):
        fail("%s: needs two or more sieves with passing percentages in [0, 100] that do not fall with size" % path)
    rows[0] = (rows[0][0], 0.0)  # no mass below the smallest sieve
    return rows


def size_at(curve, p):
    """Inverse of the passing curve (linear in log size), p in [0, 1]."""
    for (d0, p0), (d1, p1) in zip(curve, curve[1:]):
        if p <= p1 and p1 > p0:
            t = (p - p0) / (p1 - p0)
            return math.exp(math.log(d0) + max(0.0, min(1.0, t)) * (math.log(d1) - math.log(d0)))
    return curve[-1][0]


def measure(files, o):
    with tempfile.TemporaryDirectory() as tmp:
        table = os.path.join(tmp, "shape.csv")
        r = subprocess.run([o["lsgrain"], "shape", *files, "--units", o["units"], "-N", o["resolution"], "--csv", table],
                           capture_output=True, text=True)
        if r.returncode != 0:
            fail((r.stderr.strip().splitlines() or ["lsgrain shape failed"])[-1])
        with open(table) as f:
            rows = list(csv.DictReader(f))
    by = {os.path.abspath(r["source"]): r for r in rows}
    return [(float(by[os.path.abspath(f)]["I_m"]), float(by[os.path.abspath(f)]["volume_m3"])) for f in files]


def main(argv):
    files, o = args(argv)
    curve = grading(o["grading"])
    m = measure(files, o)
    order = sorted(range(len(files)), key=lambda k: m[k][0])  # by size: the stones keep their rank
    shape = [m[k][1] / m[k][0] ** 3 for k in order]  # volume / I^3
    n = len(order)
    size = [size_at(curve, (j + 0.5) / n) for j in range(n)]  # start: by number
    for _ in range(200):
        mass = [v * s ** 3 for v, s in zip(shape, size)]
        total, run, new = sum(mass), 0.0, []
        for x in mass:
            new.append(size_at(curve, (run + 0.5 * x) / total))
            run += x
        done = max(abs(a / b - 1) for a, b in zip(new, size)) < 1e-12
        size = new
        if done:
            break
    out_dir = os.path.dirname(os.path.abspath(o["out"]))
    rows = []
    for j, k in enumerate(order):
        i_m, vol = m[k]
        scale = size[j] / i_m
        rows.append((os.path.relpath(os.path.abspath(files[k]), out_dir), scale, i_m, size[j], vol * scale ** 3))
    rows.sort()
    write_csv(o["out"], [["file", "scale", "I_m", "target_I_m", "volume_m3"]] +
              [[r[0], "%.9g" % r[1], "%.6g" % r[2], "%.6g" % r[3], "%.6g" % r[4]] for r in rows],
              "# %d stones scaled to %s (band middles), each by its intermediate axis I: make_shape_set.py\n" % (n, o["grading"]))
    total = sum(r[4] for r in rows)
    print("%s: %d stones; passing by mass (target band middle):" % (o["out"], n))
    for d, p in curve:
        got = sum(r[4] for r in rows if r[3] <= d) / total
        print("  %5.1f mm: %5.1f %% (%5.1f %%)" % (1e3 * d, 100 * got, 100 * p))


if __name__ == "__main__":
    main(sys.argv[1:])
