#include "lsgrain/clumps/clump_frame.h"

namespace lsgrain {

std::vector<ClumpSphere> toBodyFrame(const std::vector<ClumpSphere>& spheres, const MassProperties& clump)
{
    std::vector<ClumpSphere> out;
    out.reserve(spheres.size());
    for (const auto& s : spheres) out.push_back({clump.principalAxes.transpose() * (s.centre - clump.centroid), s.radius});
    return out;
}

}  // namespace lsgrain
