// levelSetToMesh: triangle mesh of an iso-surface of a level set (tools::volumeToMesh,
// adaptivity 0, quads split into two triangles), outward wound, metres.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

Mesh levelSetToMesh(const openvdb::FloatGrid& grid, double isovalue = 0.0);

}  // namespace lsgrain
