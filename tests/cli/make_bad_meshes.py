#!/usr/bin/env python3
"""Write the bad inputs of the CLI error tests from one good binary STL (stdlib only).

usage: make_bad_meshes.py GOOD.stl OUTDIR
writes open.stl (last 3 triangles removed), empty.stl, garbage.stl, nan.stl (one NaN coordinate),
flat.stl (closed but zero volume: two triangles back to back), huge.stl (coordinates x 1e9),
tetra.stl (a closed 30 mm tetrahedron: 4 vertices, too few for APSS).
"""
import os
import struct
import sys

good, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
data = open(good, "rb").read()
n = struct.unpack_from("<I", data, 80)[0]
tris = [data[84 + 50 * i: 84 + 50 * (i + 1)] for i in range(n)]


def stl(path, triangles):
    with open(os.path.join(out, path), "wb") as f:
        f.write(b"lsgrain test".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(t)


def tri(a, b, c):
    return struct.pack("<12fH", 0, 0, 0, *a, *b, *c, 0)


stl("open.stl", tris[:-3])
open(os.path.join(out, "empty.stl"), "wb").close()
with open(os.path.join(out, "garbage.stl"), "wb") as f:
    f.write(bytes((i * 7919 + 13) % 256 for i in range(4099)))
nan = bytearray(tris[0])
struct.pack_into("<f", nan, 12 + 4, float("nan"))  # y of the first vertex
stl("nan.stl", [bytes(nan)] + tris[1:])
a, b, c = (0.0, 0.0, 0.0), (0.05, 0.0, 0.0), (0.0, 0.05, 0.0)
stl("flat.stl", [tri(a, b, c), tri(a, c, b)])
big = []
for t in tris:
    v = list(struct.unpack_from("<12f", t))
    big.append(struct.pack("<12fH", *(v[:3] + [x * 1e9 for x in v[3:]]), 0))
stl("huge.stl", big)
p0, p1, p2, p3 = (0.0, 0.0, 0.0), (0.03, 0.0, 0.0), (0.0, 0.03, 0.0), (0.0, 0.0, 0.03)
stl("tetra.stl", [tri(p0, p2, p1), tri(p0, p1, p3), tri(p0, p3, p2), tri(p1, p2, p3)])
