// toBodyFrame: a clump's spheres in its body frame, the frame DEM codes' clump templates use:
// origin at the clump's own centroid, x, y, z along its principal axes of I1 <= I2 <= I3
// (right-handed), so its inertia tensor there is diag(I1, I2, I3). `clump` is the union's mass
// properties (clumps/clump_fidelity.h), in the spheres' present frame.
#pragma once
#include "lsgrain/clumps/clump.h"
#include "lsgrain/levelset/mass_properties.h"

namespace lsgrain {

std::vector<ClumpSphere> toBodyFrame(const std::vector<ClumpSphere>& spheres, const MassProperties& clump);

}  // namespace lsgrain
