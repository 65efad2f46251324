#include "lsgrain/levelset/check_level_set.h"

#include "lsgrain/error.h"
#include "lsgrain/levelset/voxel_size.h"

#include <cmath>

namespace lsgrain {

void checkLevelSet(const openvdb::FloatGrid& grid, const std::string& context)
{
    if (grid.getGridClass() != openvdb::GRID_LEVEL_SET) throw Error(context + ": not a level-set grid");
    const auto& xf = grid.transform();
    const openvdb::Vec3d h = grid.voxelSize();
    if (!xf.isLinear() || !xf.hasUniformScale() || std::abs(h[0] - h[1]) > 1e-9 * h[0] || std::abs(h[0] - h[2]) > 1e-9 * h[0])
        throw Error(context + ": voxels are not uniform cubes (voxel " + num(h[0]) + " x " + num(h[1]) + " x " + num(h[2]) + " m)");
    validateVoxelSize(h[0], context);
    const double bg = grid.background();
    if (!std::isfinite(bg)) throw Error(context + ": background is not a finite number");
    if (bg < 0.0)
        throw Error(context + ": background " + num(bg) + " m is negative: inside-out (lsgrain and OpenVDB level sets are positive outside)");
    if (bg < h[0]) throw Error(context + ": narrow band " + num(bg) + " m is thinner than one voxel (" + num(h[0]) + " m)");
    if (grid.tree().activeVoxelCount() == 0) throw Error(context + ": holds no active voxels (empty level set)");
    for (auto it = grid.tree().cbeginValueAll(); it; ++it)
        if (!std::isfinite(*it)) {
            const openvdb::Coord c = it.getCoord();
            throw Error(context + ": holds a non-finite value at voxel (" + std::to_string(c.x()) + ", " +
                        std::to_string(c.y()) + ", " + std::to_string(c.z()) + ")");
        }
}

}  // namespace lsgrain
