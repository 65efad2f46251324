// writePlyWithScalars: a mesh as binary little-endian PLY with per-vertex float properties
// (e.g. curvature in 1/m and r_a in m). MeshLab reads only a vertex `quality` and colours, so
// one scalar (`quality`) is also written as both: `quality` (NaN as 0) and red/green/blue from a
// diverging map (blue negative, white 0, red positive, clipped at the 95th percentile of |value|;
// NaN grey), which MeshLab shows at once. ParaView's PLY reader shows none of these: give it the
// .vtp of writeVtpSurface (io/vtp_surface.h). Written to a temporary and renamed. Coordinates in m.
#pragma once
#include "lsgrain/mesh/mesh.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

/// `scalars`: (property name, one value per vertex); `quality`: the name of the one also written
/// as quality and colours ("" = none). Throws lsgrain::Error "<path>: <problem>".
void writePlyWithScalars(const std::string& path, const Mesh& mesh,
                         const std::vector<std::pair<std::string, std::vector<double>>>& scalars, const std::string& quality = "");

/// The colour writePlyWithScalars gives `value` with the scale `limit` (> 0): RGB, 0..255.
std::array<unsigned char, 3> divergingColour(double value, double limit);

}  // namespace lsgrain
