"""Headless Blender (bpy) half of tests/cli/blender_vdb.sh: import an lsgrain .vdb as a user does
(File > Import > OpenVDB), list its grids, and mesh one with the Volume to Mesh modifier set as
docs/dcc.md says (grid name, threshold 0, adaptivity 0, resolution mode GRID). Prints one line per
grid and a MESH line: vertex count, signed volume (m^3, > 0: outward normals) and bounding box (m).
usage: blender -b --factory-startup --python-exit-code 5 --python blender_import.py -- FILE.vdb GRID"""
import os
import sys

import bpy
import numpy as np

path, grid = sys.argv[sys.argv.index("--") + 1:][:2]
for ob in list(bpy.data.objects):
    bpy.data.objects.remove(ob, do_unlink=True)
folder, name = os.path.split(os.path.abspath(path))
result = bpy.ops.object.volume_import(filepath=path, directory=folder + os.sep, files=[{"name": name}], relative_path=False)
volumes = [o for o in bpy.data.objects if o.type == "VOLUME"]
assert result == {"FINISHED"} and len(volumes) == 1, (result, volumes)
vol = volumes[0]
assert vol.data.grids.load(), vol.data.grids.error_message
for g in vol.data.grids:
    print(f"GRID {g.name} {g.data_type} loaded={g.load()}")

me = bpy.data.meshes.new("mesh")
ob = bpy.data.objects.new("mesh", me)
bpy.context.scene.collection.objects.link(ob)
mod = ob.modifiers.new("VolumeToMesh", "VOLUME_TO_MESH")
mod.object, mod.grid_name, mod.threshold, mod.adaptivity, mod.resolution_mode = vol, grid, 0.0, 0.0, "GRID"
dg = bpy.context.evaluated_depsgraph_get()
dg.update()
ev = ob.evaluated_get(dg)
m = ev.to_mesh()
n = len(m.vertices)
co = np.empty(3 * n)
m.vertices.foreach_get("co", co)
co = co.reshape(n, 3) @ np.array(ev.matrix_world)[:3, :3].T + np.array(ev.matrix_world)[:3, 3]
m.calc_loop_triangles()
tri = np.empty(3 * len(m.loop_triangles), dtype=np.int64)
m.loop_triangles.foreach_get("vertices", tri)
tri = tri.reshape(-1, 3)
volume = np.einsum("ij,ij->i", co[tri[:, 0]], np.cross(co[tri[:, 1]], co[tri[:, 2]])).sum() / 6
lo, hi = co.min(0), co.max(0)
print("MESH verts=%d triangles=%d volume_m3=%.9g lo=%.9g,%.9g,%.9g hi=%.9g,%.9g,%.9g" % (n, len(tri), volume, *lo, *hi))
