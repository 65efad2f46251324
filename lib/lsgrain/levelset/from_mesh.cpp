#include "lsgrain/levelset/from_mesh.h"

#include "lsgrain/error.h"

#include <cmath>
#include <openvdb/tools/MeshToVolume.h>

namespace lsgrain {

openvdb::FloatGrid::Ptr levelSetFromMesh(const Mesh& mesh, double voxelSize, double halfWidthVoxels)
{
    if (!(voxelSize > 0.0) || !std::isfinite(voxelSize)) throw Error("voxel size must be positive");
    if (!(halfWidthVoxels >= 2.0)) throw Error("narrow-band half-width must be at least 2 voxels");
    const auto xform = openvdb::math::Transform::createLinearTransform(voxelSize);
    std::vector<openvdb::Vec3s> points;
    points.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) points.emplace_back(float(v.x()), float(v.y()), float(v.z()));
    std::vector<openvdb::Vec3I> tris;
    tris.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
    auto grid = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, points, tris, float(halfWidthVoxels));
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    return grid;
}

}  // namespace lsgrain
