// sphereClump: an overlapping-sphere clump of a level-set particle, every sphere inside the solid
// (centre at a voxel centre c, radius -phi(c) from the interior distance transform), placed
// greedily: each step adds the medial candidate (clumps/sphere_candidates.h) that adds the most
// volume to the union, measured with the paper's smoothed Heaviside on the grid's lattice
// (clumps/clump_coverage.h) - greedy maximum coverage, evaluated lazily (Minoux 1978: a gain
// only falls as the union grows), in the spirit of the distance-transform clump generators
// (Angelidakis et al. 2021, CLUMP, SoftwareX 15:100735). Stops at the first rule of `options`
// met. Candidates are evaluated in fixed batches on TBB's threads: the result does not depend on
// the thread count. Throws lsgrain::Error on a grid that is not a level set or has no interior.
#pragma once
#include "lsgrain/clumps/clump.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

Clump sphereClump(const openvdb::FloatGrid& grid, const ClumpOptions& options);

}  // namespace lsgrain
