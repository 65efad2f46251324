"""Benchmark: the Python module's overhead on the main job's abrasion (target: within 5 %).

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python.py [build/apps/lsgrain/lsgrain] [REPEATS]

Runs `lsgrain abrade assets/particles/*.stl` (the main job's abrasion: default levels and
resolution) and `lsgrain.abrade_files` on the same inputs, alternately, REPEATS times each (default
1), into temporary folders, and prints each wall time and the ratio of the medians (Python / CLI).
Both write the same files (checked: abrasion.csv identical).
"""
import filecmp
import glob
import os
import statistics
import subprocess
import sys
import tempfile
import time

import lsgrain

here = os.path.dirname(os.path.abspath(__file__))
cli = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build", "apps", "lsgrain", "lsgrain")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 1
inputs = sorted(glob.glob(os.path.join(here, "..", "assets", "particles", "*.stl")))

t_cli, t_py = [], []
with tempfile.TemporaryDirectory() as tmp:
    for r in range(repeats):
        a, b = os.path.join(tmp, f"cli{r}"), os.path.join(tmp, f"py{r}")
        t0 = time.perf_counter()
        subprocess.run([cli, "abrade", *inputs, "--out", a], check=True, capture_output=True)
        t_cli.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        lsgrain.abrade_files(inputs, b)
        t_py.append(time.perf_counter() - t0)
        same = filecmp.cmp(os.path.join(a, "abrasion.csv"), os.path.join(b, "abrasion.csv"), shallow=False)
        print(f"run {r + 1}: CLI {t_cli[-1]:.2f} s, Python {t_py[-1]:.2f} s, abrasion.csv identical: {same}")
        if not same:
            sys.exit("the two abrasion.csv differ")
ratio = statistics.median(t_py) / statistics.median(t_cli)
print(f"{len(inputs)} particles: Python / CLI wall time = {ratio:.3f} (target <= 1.05)")
