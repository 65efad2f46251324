// clumpLevelSet: the level set of a union of spheres on a given lattice, phi = min_s (|x - c_s| - r_s)
// (m; the exact distance outside the union, an upper bound inside), a narrow band of
// `halfWidthVoxels` each side, the interior as inactive -background tiles: an ordinary lsgrain
// particle grid (massProperties, measureLevelSet, dem/shape and lsgrain triaxial take it).
#pragma once
#include "lsgrain/clumps/clump.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

openvdb::FloatGrid::Ptr clumpLevelSet(const std::vector<ClumpSphere>& spheres, const openvdb::math::Transform& transform,
                                      double halfWidthVoxels, const std::string& name);

}  // namespace lsgrain
