// ParticleOptions: how a mesh becomes a level-set particle. SI units.
#pragma once
#include "lsgrain/defaults.h"
#include "lsgrain/levelset/voxel_size.h"  // kMinVoxelSize, kMaxVoxelSize, validateVoxelSize

#include <string>

namespace lsgrain {

struct ParticleOptions {
    int resolution = 50;          ///< N = D_eq / voxel size (paper: D/d_grid = 50)
    double voxelSize = 0.0;       ///< m; > 0: this voxel for every particle, instead of `resolution`
    double halfWidthVoxels = 5.0; ///< narrow band each side, voxels (curvature flow needs ~5)
    double density = kDefaultDensity; ///< kg/m^3 (granite-like ballast)
    double epsilonVoxels = 1.5;   ///< smoothed-Heaviside half-width, voxels (Appendix A.1)
};

/// Throws lsgrain::Error naming the bad option (resolution 8..1000, half-width 3..20 voxels,
/// density 1..30000 kg/m^3, eps 0.5..half-width).
void validate(const ParticleOptions& options);

}  // namespace lsgrain
