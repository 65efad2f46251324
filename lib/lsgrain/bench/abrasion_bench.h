// The abrasion benchmark (../shared/bench/abrasion, scripts/bench_abrade.sh): FireyFlow on a
// rounded cube, or a sphere, to the mass-loss levels, timed, with the Gauss-Bonnet check of the
// rate. Units: m, s.
#pragma once
#include "lsgrain/abrasion/abrade_levels.h"

#include <openvdb/openvdb.h>

#include <vector>

namespace lsgrain {

/// The baselines' particle: unit cube rounded by r = 0.15, D/dx = 50, 4 voxels of padding, voxel
/// (i,j,k) sampling the SDF at i dx - c; narrow band of halfWidth voxels.
openvdb::FloatGrid::Ptr roundedCubeLevelSet(double halfWidth);

struct AbrasionBench {
    std::vector<AbrasionLevel> levels;  ///< abradeToLevels's, the fresh particle first
    double wallSeconds = 0;
    /// Gauss-Bonnet: a convex body loses volume at 4 pi b, so the last level's mean rate over
    /// 4 pi b, minus 1.
    double rateError = 0;
};

/// abradeToLevels on `grid`, timed.
AbrasionBench benchAbrasion(const openvdb::FloatGrid& grid, const AbrasionOptions& options);

}  // namespace lsgrain
