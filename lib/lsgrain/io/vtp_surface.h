// writeVtpSurface: a triangle mesh as VTK XML PolyData (.vtp) with named per-vertex arrays, what
// ParaView shows as point data (its PLY reader drops a PLY's own vertex properties). Put the unit
// in each array's name (curvature_1_per_m, r_a_m). Infinite values are written as NaN (ParaView's
// colour range ignores NaN, not inf). Written atomically. Coordinates in m.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

/// Throws lsgrain::Error "<path>: <problem>" when an array's length is not the vertex count or
/// the file cannot be written.
void writeVtpSurface(const std::string& path, const Mesh& mesh,
                     const std::vector<std::pair<std::string, std::vector<double>>>& pointArrays);

}  // namespace lsgrain
