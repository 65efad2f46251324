// VDB file I/O. writeVdb writes grids atomically (temporary, checked,
// fsync, rename: a full disk is an error naming the file, and a previous file stays); readLevelSets returns every
// float level-set grid in a file, readLevelSet the one of a name. Errors name the file: not a regular
// file (io/input_file.h), not a VDB, truncated, no level set, a grid that is no usable level set
// (levelset/check_level_set.h). A grid whose narrow band is thinner than the one lsgrain builds
// (ParticleOptions::halfWidthVoxels, 5 voxels: the abrasion flow's speed cutoff; other tools write 3)
// is widened to it (levelset/widen_band.h), with one warning "PATH: grid 'NAME': narrow band ... widened ...".
#pragma once
#include "lsgrain/error.h"

#include <openvdb/openvdb.h>
#include <string>
#include <vector>

namespace lsgrain {

void writeVdb(const std::string& path, const openvdb::GridPtrVec& grids);

std::vector<openvdb::FloatGrid::Ptr> readLevelSets(const std::string& path, const WarningSink& warnings = {});

/// The grid named `name` among `grids` (read from `path`), the first one when `name` is empty.
/// Throws lsgrain::Error "PATH: no level-set grid named 'NAME'" when none is.
openvdb::FloatGrid::Ptr levelSetNamed(const std::vector<openvdb::FloatGrid::Ptr>& grids, const std::string& name,
                                      const std::string& path);

/// levelSetNamed(readLevelSets(path), name, path).
openvdb::FloatGrid::Ptr readLevelSet(const std::string& path, const std::string& name);

}  // namespace lsgrain
