// VDB file I/O. writeVdb writes grids atomically (temporary, checked, fsync, rename:
// a full disk is an error naming the file, and a previous file stays); readLevelSets returns every
// float level-set grid in a file. Errors name the file: missing, not a VDB, truncated, no level set.
#pragma once
#include <openvdb/openvdb.h>
#include <string>
#include <vector>

namespace lsgrain {

void writeVdb(const std::string& path, const openvdb::GridPtrVec& grids);

std::vector<openvdb::FloatGrid::Ptr> readLevelSets(const std::string& path);

}  // namespace lsgrain
