#!/usr/bin/env bash
# `pip install .` offline into a fresh venv (Debian's setuptools and wheel through
# --system-site-packages, pybind11-dev for CMake; no index, no build isolation): the module imports from the venv with its
# own liblsgrain (lsgrain.libs/, RUNPATH $ORIGIN/lsgrain.libs), has the project's version, and
# measures a sphere. Skips (77) where python3-venv, setuptools, wheel or pybind11 is missing.
# usage: pip_install.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
py=/usr/bin/python3  # Debian's: NumPy and the build tools are its packages
skip() { echo "SKIP: $1"; exit 77; }
[ -x $py ] || skip "no $py"
$py -c "import venv, ensurepip" 2>/dev/null || skip "python3 -m venv needs Debian's python3-venv"
for m in setuptools wheel numpy; do $py -c "import $m" 2>/dev/null || skip "no $m for $py (Debian: python3-$m)"; done
[ -f /usr/lib/cmake/pybind11/pybind11Config.cmake ] || [ -f /usr/share/cmake/pybind11/pybind11Config.cmake ] || skip "no pybind11 for CMake (Debian: pybind11-dev)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
$py -m venv --system-site-packages venv || { echo "FAIL: python3 -m venv"; exit 1; }
t0=$(date +%s)
venv/bin/pip install --no-index --no-build-isolation "$src" > pip.log 2>&1 || { echo "FAIL: pip install: $(tail -15 pip.log)"; exit 1; }
echo "pip install: $(( $(date +%s) - t0 )) s"
version=$(sed -nE 's/^project\(lsgrain VERSION ([0-9.]+).*/\1/p' "$src/CMakeLists.txt")
venv/bin/python - "$version" <<'PY'
import math, os, sys
import numpy as np
import lsgrain

fail = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: fail.append(what)

venv = os.path.abspath("venv")
check(lsgrain.__file__.startswith(venv + "/"), "imported from the venv: " + lsgrain.__file__)
check(lsgrain.__version__ == sys.argv[1], "version %s (CMakeLists.txt: %s)" % (lsgrain.__version__, sys.argv[1]))
libs = [l.split()[-1] for l in open("/proc/self/maps") if "liblsgrain" in l]
check(bool(libs) and all(p.startswith(venv + "/") and "/lsgrain.libs/" in p for p in libs),
      "liblsgrain loaded from the venv's lsgrain.libs/: " + (libs[0] if libs else "not loaded"))

# An icosphere of radius 20 mm (icosahedron subdivided 3 times, 1280 triangles).
t = (1 + 5 ** 0.5) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
     (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
     (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
v = [np.array(p, float) / np.linalg.norm(p) for p in v]
for _ in range(3):
    mid, g = {}, []
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            p = v[a] + v[b]
            v.append(p / np.linalg.norm(p)); mid[k] = len(v) - 1
        return mid[k]
    for a, b, c in f:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    f = g
r = 0.02
mesh = lsgrain.Mesh(np.array(v) * r, np.array(f, dtype=np.int64))
rec = lsgrain.measure(lsgrain.make_particle(mesh, resolution=40))
V = mesh.volume_m3  # the polyhedron's own volume (divergence theorem), independent of the level set
deq = (6 * V / math.pi) ** (1 / 3)
print("mesh volume %.6g m3 (sphere %.6g), level set %.6g m3, D_eq %.6g m (mesh %.6g)"
      % (V, 4 / 3 * math.pi * r ** 3, rec.volume_m3, rec.deq_m, deq))
# The bias-corrected Appendix volume at 40 voxels per D_eq: 0.001 % off the mesh's here
# (build/python); 0.5 % still fails a wrong scale, unit or a module that did not measure.
check(abs(rec.volume_m3 / V - 1) < 0.005, "volume within 0.5 %% of the mesh's: %.5f" % (rec.volume_m3 / V))
check(abs(rec.deq_m / deq - 1) < 0.002, "D_eq within 0.2 %% (a third of the volume's): %.5f" % (rec.deq_m / deq))
sys.exit(1 if fail else 0)
PY
rc=$?
runpath=$(readelf -d venv/lib/python3*/site-packages/lsgrain.cpython-*.so 2>/dev/null | grep -oE 'R(UN)?PATH.*' )
echo "module: $runpath"
echo "$runpath" | grep -qF '[$ORIGIN/lsgrain.libs]' || { echo "FAIL: the module's RUNPATH is not \$ORIGIN/lsgrain.libs alone"; rc=1; }
exit $rc
