// levelSetToMesh: triangle mesh of an iso-surface of a level set (tools::volumeToMesh, quads
// split into two triangles), outward wound, metres.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

/// adaptivity in [0, 1]: 0 keeps every voxel's polygon; higher merges flat regions (fewer triangles).
Mesh levelSetToMesh(const openvdb::FloatGrid& grid, double isovalue = 0.0, double adaptivity = 0.0);

}  // namespace lsgrain
