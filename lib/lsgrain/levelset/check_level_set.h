// checkLevelSet: refuse a grid that is not a usable particle level set.
// Input: a float grid read from outside (a .vdb file); context names it in messages ("a.vdb: grid 'A05.0'").
// Checks: class level set; a uniform, axis-aligned linear transform whose voxel lies in
// [kMinVoxelSize, kMaxVoxelSize] m; a finite, positive background of at least one voxel (positive
// outside, as OpenVDB's level sets are); every value finite; some active voxels.
// Throws lsgrain::Error with one line "CONTEXT: problem"; returns nothing.
#pragma once
#include <openvdb/openvdb.h>
#include <string>

namespace lsgrain {

void checkLevelSet(const openvdb::FloatGrid& grid, const std::string& context);

}  // namespace lsgrain
