#include "lsgrain/shape/measure_level_set.h"

#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/shape/shape_indices.h"
#include "lsgrain/shape/surface_measures.h"

#include <openvdb/tools/Interpolation.h>

namespace lsgrain {

std::vector<Eigen::Vector3d> levelSetNormals(const openvdb::FloatGrid& grid, const Mesh& surface)
{
    // Central differences of the trilinearly interpolated phi, step 1/4 voxel: smooth enough to
    // remove the iso-surface's faceting (sphere: 0.8 -> 0.3 deg), short enough to keep edges sharp
    // (a half-voxel step blurs a cube's edges and loses 1.1 deg of its alpha_p).
    const double h = 0.25 * grid.voxelSize()[0];
    // GridSampler keeps a reference to its accessor: the accessor must outlive it.
    const openvdb::FloatGrid::ConstAccessor acc = grid.getConstAccessor();
    openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler> s(acc, grid.transform());
    std::vector<Eigen::Vector3d> out(surface.triangles.size());
    for (std::size_t i = 0; i < surface.triangles.size(); ++i) {
        const auto& t = surface.triangles[i];
        const Eigen::Vector3d c = (surface.vertices[t[0]] + surface.vertices[t[1]] + surface.vertices[t[2]]) / 3.0;
        Eigen::Vector3d g;
        for (int a = 0; a < 3; ++a) {
            openvdb::Vec3d p(c.x(), c.y(), c.z()), q = p;
            p[a] += h;
            q[a] -= h;
            g[a] = s.wsSample(p) - s.wsSample(q);
        }
        const double n = g.norm();
        out[i] = n > 0 ? Eigen::Vector3d(g / n) : Eigen::Vector3d::Zero();
    }
    return out;
}

ShapeRecord measureLevelSet(const openvdb::FloatGrid& grid, double density, double epsilonVoxels)
{
    ShapeRecord r;
    r.name = grid.getName();
    r.voxelSize = grid.voxelSize()[0];
    r.mass = massProperties(grid, density, epsilonVoxels);
    if (auto m = grid.getMetadata<openvdb::StringMetadata>("lsgrain_source")) r.source = m->value();
    if (auto m = grid.getMetadata<openvdb::Int32Metadata>("lsgrain_resolution")) r.resolution = m->value();
    const Mesh surface = levelSetToMesh(grid);
    const auto normals = levelSetNormals(grid, surface);
    r.indices = shapeIndices(r.mass, surfaceMeasures(surface, r.mass.centroid, &normals));
    return r;
}

}  // namespace lsgrain
