#include "lsgrain/clumps/clump_level_set.h"

#include "lsgrain/clumps/dense_field.h"
#include "lsgrain/error.h"

#include <cmath>
#include <limits>
#include <openvdb/tools/Prune.h>

namespace lsgrain {

openvdb::FloatGrid::Ptr clumpLevelSet(const std::vector<ClumpSphere>& spheres, const openvdb::math::Transform& xform,
                                      double halfWidthVoxels, const std::string& name)
{
    if (spheres.empty()) throw Error("clump '" + name + "' has no sphere");
    const double h = xform.voxelSize()[0];
    const float bg = float(halfWidthVoxels * h);
    const int pad = int(std::ceil(halfWidthVoxels)) + 1;
    openvdb::CoordBBox box;
    for (const auto& s : spheres) {
        const double ext = s.radius + pad * h;
        box.expand(xform.worldToIndexCellCentered(openvdb::Vec3d(s.centre[0] - ext, s.centre[1] - ext, s.centre[2] - ext)));
        box.expand(xform.worldToIndexCellCentered(openvdb::Vec3d(s.centre[0] + ext, s.centre[1] + ext, s.centre[2] + ext)));
    }
    DenseField phi(box, std::numeric_limits<float>::max());
    // Each sphere over its own ball of radius r + pad voxels, min: order-independent. A voxel
    // farther off has d >= pad h > bg from that sphere, which cannot change what is written.
    const openvdb::Coord o = box.min();
    for (const auto& s : spheres) {
        const openvdb::Vec3d c = xform.worldToIndex(openvdb::Vec3d(s.centre[0], s.centre[1], s.centre[2]));
        const double R = s.radius / h + pad, R2 = R * R;
        for (int k = std::max(0, int(std::floor(c[2] - R)) - o[2]); k <= std::min(phi.nz - 1, int(std::ceil(c[2] + R)) - o[2]); ++k)
            for (int j = std::max(0, int(std::floor(c[1] - R)) - o[1]); j <= std::min(phi.ny - 1, int(std::ceil(c[1] + R)) - o[1]); ++j) {
                const double dy = o[1] + j - c[1], dz = o[2] + k - c[2], dyz = dy * dy + dz * dz;
                if (dyz > R2) continue;
                const double w = std::sqrt(R2 - dyz);
                float* row = &phi.at(0, j, k);
                for (int i = std::max(0, int(std::floor(c[0] - w)) - o[0]); i <= std::min(phi.nx - 1, int(std::ceil(c[0] + w)) - o[0]); ++i) {
                    const double dx = o[0] + i - c[0];
                    const float d = float(std::sqrt(dx * dx + dy * dy + dz * dz) * h - s.radius);
                    row[i] = std::min(row[i], d);
                }
            }
    }
    auto grid = openvdb::FloatGrid::create(bg);
    grid->setTransform(xform.copy());
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    grid->setName(name);
    auto acc = grid->getAccessor();
    for (int k = 0; k < phi.nz; ++k)
        for (int j = 0; j < phi.ny; ++j)
            for (int i = 0; i < phi.nx; ++i) {
                const float v = phi.at(i, j, k);
                const openvdb::Coord ijk = box.min() + openvdb::Coord(i, j, k);
                if (v >= bg) continue;
                if (v > -bg) acc.setValueOn(ijk, v);
                else acc.setValueOff(ijk, -bg);
            }
    openvdb::tools::pruneLevelSet(grid->tree());
    return grid;
}

}  // namespace lsgrain
