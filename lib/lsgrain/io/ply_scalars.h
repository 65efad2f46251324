// writePlyWithScalars: a mesh as binary little-endian PLY with per-vertex float properties
// (e.g. curvature in 1/m and r_a in m) that MeshLab and ParaView show as scalar fields.
// Written to a temporary and renamed (no partial file). Coordinates in m.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

/// `scalars`: (property name, one value per vertex). Throws lsgrain::Error "<path>: <problem>".
void writePlyWithScalars(const std::string& path, const Mesh& mesh,
                         const std::vector<std::pair<std::string, std::vector<double>>>& scalars);

}  // namespace lsgrain
