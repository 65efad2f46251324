// VDB file I/O. writeVdb writes grids atomically (temporary + rename); readLevelSets returns every
// float level-set grid in a file, readLevelSet the one of a name. Errors name the file: missing, not a VDB, truncated, no level set.
#pragma once
#include <openvdb/openvdb.h>
#include <string>
#include <vector>

namespace lsgrain {

void writeVdb(const std::string& path, const openvdb::GridPtrVec& grids);

std::vector<openvdb::FloatGrid::Ptr> readLevelSets(const std::string& path);

/// The grid named `name` among `grids` (read from `path`), the first one when `name` is empty.
/// Throws lsgrain::Error "PATH: no level-set grid named 'NAME'" when none is.
openvdb::FloatGrid::Ptr levelSetNamed(const std::vector<openvdb::FloatGrid::Ptr>& grids, const std::string& name,
                                      const std::string& path);

/// levelSetNamed(readLevelSets(path), name, path).
openvdb::FloatGrid::Ptr readLevelSet(const std::string& path, const std::string& name);

}  // namespace lsgrain
