#include "lsgrain/levelset/to_mesh.h"

#include "lsgrain/error.h"

#include <cmath>
#include <openvdb/tools/VolumeToMesh.h>

namespace lsgrain {

Mesh levelSetToMesh(const openvdb::FloatGrid& grid, double isovalue, double adaptivity)
{
    const double bg = grid.background();
    if (!(std::abs(isovalue) < bg))
        throw Error("grid '" + grid.getName() + "': iso-value " + num(isovalue) + " m lies outside its narrow band (|iso| < " + num(bg) + " m)");
    if (!(adaptivity >= 0.0 && adaptivity <= 1.0))
        throw Error("grid '" + grid.getName() + "': mesh adaptivity " + num(adaptivity) + " is outside [0, 1]");
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(grid, points, tris, quads, isovalue, adaptivity);
    Mesh m;
    m.vertices.reserve(points.size());
    for (const auto& p : points) m.vertices.emplace_back(p[0], p[1], p[2]);
    m.triangles.reserve(tris.size() + 2 * quads.size());
    // OpenVDB winds level-set polygons inward; reverse them for outward normals.
    for (const auto& q : quads) {
        m.triangles.push_back({int(q[0]), int(q[2]), int(q[1])});
        m.triangles.push_back({int(q[0]), int(q[3]), int(q[2])});
    }
    for (const auto& t : tris) m.triangles.push_back({int(t[0]), int(t[2]), int(t[1])});
    return m;
}

}  // namespace lsgrain
