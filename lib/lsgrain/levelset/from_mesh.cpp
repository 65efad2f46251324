#include "lsgrain/levelset/from_mesh.h"

#include "lsgrain/error.h"
#include "lsgrain/levelset/voxel_size.h"

#include <cmath>
#include <numeric>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/MeshToVolume.h>

namespace lsgrain {
namespace {

openvdb::FloatGrid::Ptr shellLevelSet(const Mesh& mesh, const std::vector<int>& tris, bool flip,
                                      const openvdb::math::Transform& xform, float halfWidth)
{
    std::vector<openvdb::Vec3s> points;
    points.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) points.emplace_back(float(v.x()), float(v.y()), float(v.z()));
    std::vector<openvdb::Vec3I> faces;
    faces.reserve(tris.size());
    for (int t : tris) {
        const auto& f = mesh.triangles[t];
        faces.emplace_back(f[0], flip ? f[2] : f[1], flip ? f[1] : f[2]);
    }
    return openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(xform, points, faces, halfWidth);
}

/// Triangles grouped by vertex-connected component.
std::vector<std::vector<int>> components(const Mesh& mesh)
{
    std::vector<int> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const auto& t : mesh.triangles) {
        const int a = find(t[0]);
        parent[find(t[1])] = a;
        parent[find(t[2])] = a;
    }
    std::vector<int> id(mesh.vertices.size(), -1);
    std::vector<std::vector<int>> out;
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
        const int r = find(mesh.triangles[t][0]);
        if (id[r] < 0) {
            id[r] = int(out.size());
            out.emplace_back();
        }
        out[id[r]].push_back(t);
    }
    return out;
}

}  // namespace

openvdb::FloatGrid::Ptr levelSetFromMesh(const Mesh& mesh, double voxelSize, double halfWidthVoxels)
{
    validateVoxelSize(voxelSize, "");
    if (!(halfWidthVoxels >= 2.0)) throw Error("narrow-band half-width must be at least 2 voxels");
    const auto xform = openvdb::math::Transform::createLinearTransform(voxelSize);
    const float hw = float(halfWidthVoxels);
    const auto parts = components(mesh);
    if (parts.size() == 1) {
        auto grid = shellLevelSet(mesh, parts.front(), false, *xform, hw);
        grid->setGridClass(openvdb::GRID_LEVEL_SET);
        return grid;
    }
    // meshToLevelSet fills every enclosed region, voids included: build each shell as a solid and
    // combine, material shells (positive volume) by union, voids (wound inward) by difference.
    openvdb::FloatGrid::Ptr solid;
    std::vector<openvdb::FloatGrid::Ptr> voids;
    for (const auto& part : parts) {
        Mesh shell;
        shell.vertices = mesh.vertices;
        for (int t : part) shell.triangles.push_back(mesh.triangles[t]);
        const bool isVoid = signedVolume(shell) < 0.0;
        auto g = shellLevelSet(mesh, part, isVoid, *xform, hw);
        if (isVoid) voids.push_back(g);
        else if (!solid) solid = g;
        else openvdb::tools::csgUnion(*solid, *g);
    }
    if (!solid) throw Error("mesh has no outward-wound shell");
    for (auto& v : voids) openvdb::tools::csgDifference(*solid, *v);
    solid->setGridClass(openvdb::GRID_LEVEL_SET);
    return solid;
}

}  // namespace lsgrain
