// levelSetToMesh: triangle mesh of an iso-surface of a level set (tools::volumeToMesh, quads
// split into two triangles), outward wound, metres.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

/// isovalue (m) must lie inside the narrow band (|iso| < background): beyond it the grid holds no
/// surface. adaptivity in [0, 1]: 0 keeps every voxel's polygon; higher merges flat regions (fewer
/// triangles). Throws lsgrain::Error "grid 'NAME': ..." for either out of range (NaN included).
Mesh levelSetToMesh(const openvdb::FloatGrid& grid, double isovalue = 0.0, double adaptivity = 0.0);

}  // namespace lsgrain
