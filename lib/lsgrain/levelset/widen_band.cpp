#include "lsgrain/levelset/widen_band.h"

#include "lsgrain/error.h"

#include <cmath>
#include <openvdb/tools/ChangeBackground.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/Prune.h>

namespace lsgrain {

double bandHalfWidthVoxels(const openvdb::FloatGrid& grid) { return double(grid.background()) / grid.voxelSize()[0]; }

openvdb::FloatGrid::Ptr widenBand(const openvdb::FloatGrid& grid, double halfWidthVoxels)
{
    const double w = bandHalfWidthVoxels(grid);
    if (!(halfWidthVoxels > w * (1 + 1e-3) && halfWidthVoxels <= 20.0))  // float backgrounds: 1e-3 of slack
        throw Error("grid '" + grid.getName() + "': cannot widen a band of " + num(w) + " voxels to " + num(halfWidthVoxels) +
                    " (must be wider, at most 20)");
    // Chebyshev layers: k of them reach every voxel within k voxels (Euclidean) of the old band.
    const int layers = int(std::ceil(halfWidthVoxels - w)) + 1;
    openvdb::FloatGrid::Ptr out = openvdb::tools::dilateSdf(grid, layers, openvdb::tools::NN_FACE_EDGE_VERTEX);
    const float bg = float(halfWidthVoxels * grid.voxelSize()[0]);
    for (auto it = out->tree().beginValueOn(); it; ++it)
        if (!(std::abs(*it) < bg)) it.setValueOff();  // beyond the new band (and any voxel sweeping left unknown)
    openvdb::tools::changeLevelSetBackground(out->tree(), bg);  // every inactive value to +-bg by its sign
    openvdb::tools::pruneLevelSet(out->tree());
    out->setName(grid.getName());
    out->setGridClass(openvdb::GRID_LEVEL_SET);
    if (grid["lsgrain_half_width_voxels"]) out->insertMeta("lsgrain_half_width_voxels", openvdb::DoubleMetadata(halfWidthVoxels));
    return out;
}

}  // namespace lsgrain
