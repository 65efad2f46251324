// massProperties: mass, centroid and inertia tensor of a narrow-band level set (Appendix A.2-A.4).
// Input: a level-set FloatGrid (uniform voxels, metres, negative inside), density (kg/m^3), the
// Heaviside half-width eps in voxels (paper: 1.5). Each voxel weighs rho g^3 H(-phi) (A.1 with 1/pi).
// The interior beyond the band (inactive tiles and voxels at -background) is counted exactly, tiles
// by closed-form sums. Each voxel also carries its own cube moment g^2/12 per axis (the midpoint
// rule's exact cell term), which A.4 omits. With `corrected` (default) the O(eps^2) bias of the
// smoothed Heaviside (it counts eps^2 (1/6 - 1/pi^2) * d2M/dt2 too much, M(t) being the moment of the
// body offset outward by t: +0.14 % volume on a sphere at N = 50) is removed by a second
// difference of the same sums at phi -+ 1 voxel; `corrected = false` is A.2-A.4 as printed. Parallel over leaves, reduced in leaf order
// (deterministic whatever the thread count). Throws lsgrain::Error on a non-level-set grid.
#pragma once
#include "lsgrain/levelset/mass_properties.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

MassProperties massProperties(const openvdb::FloatGrid& grid, double density, double epsilonVoxels = 1.5,
                              bool corrected = true);

}  // namespace lsgrain
