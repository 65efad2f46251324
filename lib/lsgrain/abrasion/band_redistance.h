// redistanceBand: what tools::LevelSetTracker::track() does (dilate the narrow band by one face
// layer, normalise, trim voxels at or beyond the background value, prune), with the
// normalisation evaluated on gathered leaf blocks instead of per-voxel accessor stencils:
// `iterations` explicit Euler steps (0.3 voxel each) of phi_t = S(phi) (1 - |grad phi|),
// S = phi / sqrt(phi^2 + |D phi|^2), |grad phi| by Godunov upwinding of HJ-WENO5 one-sided
// differences (Jiang & Peng 2000). Units: the grid's (metres); float, TBB over leaves,
// deterministic.
#pragma once
#include <openvdb/openvdb.h>
#include <vector>

namespace lsgrain {

/// Buffers kept between calls (repeated calls then allocate nothing new).
struct RedistanceWorkspace {
    std::vector<float> cur, next;
};

/// Redistances the level set `grid` in place and rebuilds its band (half-width = background).
void redistanceBand(openvdb::FloatGrid& grid, int iterations = 3);
void redistanceBand(openvdb::FloatGrid& grid, int iterations, RedistanceWorkspace& work);

}  // namespace lsgrain
