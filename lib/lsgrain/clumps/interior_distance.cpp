#include "lsgrain/clumps/interior_distance.h"

#include "lsgrain/error.h"

#include <limits>
#include <openvdb/tools/LevelSetRebuild.h>
#include <tbb/parallel_for.h>

namespace lsgrain {

DenseField interiorDistance(const openvdb::FloatGrid& grid, int padVoxels, float outsideVoxels)
{
    const auto full = openvdb::tools::levelSetRebuild(grid, 0.0f, outsideVoxels, std::numeric_limits<float>::max());
    openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
    if (box.empty()) throw Error("grid '" + grid.getName() + "' has no active voxels");
    box.expand(padVoxels);
    const float outside = float(outsideVoxels * grid.voxelSize()[0]);
    DenseField d(box, outside);
    tbb::parallel_for(tbb::blocked_range<int>(0, d.nz), [&](const tbb::blocked_range<int>& r) {
        auto acc = full->getConstAccessor();
        for (int k = r.begin(); k != r.end(); ++k)
            for (int j = 0; j < d.ny; ++j)
                for (int i = 0; i < d.nx; ++i) {
                    const float v = acc.getValue(d.origin + openvdb::Coord(i, j, k));
                    d.at(i, j, k) = std::min(v, outside);
                }
    });
    return d;
}

}  // namespace lsgrain
