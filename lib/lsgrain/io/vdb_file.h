// VDB file I/O. writeVdb writes grids atomically (temporary + rename); readLevelSets returns every
// float level-set grid in a file. Errors name the file: not a regular file (io/input_file.h), not a
// VDB, truncated, no level set, a grid that is no usable level set (levelset/check_level_set.h).
// A grid whose narrow band is thinner than the one lsgrain builds (ParticleOptions::halfWidthVoxels,
// 5 voxels: the abrasion flow's speed cutoff; other tools write 3) is widened to it
// (levelset/widen_band.h), with one warning "PATH: grid 'NAME': narrow band ... widened ...".
#pragma once
#include "lsgrain/error.h"

#include <openvdb/openvdb.h>
#include <string>
#include <vector>

namespace lsgrain {

void writeVdb(const std::string& path, const openvdb::GridPtrVec& grids);

std::vector<openvdb::FloatGrid::Ptr> readLevelSets(const std::string& path, const WarningSink& warnings = {});

}  // namespace lsgrain
