// clumpFidelity: how well a clump stands for its grain, both measured the same way: mass properties
// of the grain's level set and of the clump's own (clumpLevelSet: the union of spheres on the
// grain's lattice; Appendix A.2-A.4 with the smoothed Heaviside, bias-corrected) and alpha_p (Eq. 1)
// of each level set (shape/measure_level_set.h). SI units, angles in degrees.
#pragma once
#include "lsgrain/clumps/clump.h"
#include "lsgrain/levelset/mass_properties.h"

#include <openvdb/openvdb.h>

namespace lsgrain {

struct ClumpFidelity {
    MassProperties grain, clump;           ///< world (grid) frame
    double alphaGrainDeg = 0, alphaClumpDeg = 0;
    double volumeError = 0;                ///< V_clump / V_grain - 1 (signed; <= 0 up to the smoothing: spheres lie inside)
    double inertiaError = 0;               ///< max_i |I_i,clump / I_i,grain - 1| over the principal moments
    double alphaErrorDeg = 0;              ///< alpha_p,clump - alpha_p,grain
    double surfaceError = 0;               ///< m: max over the grain's iso-surface vertices of the distance to the union
};

ClumpFidelity clumpFidelity(const openvdb::FloatGrid& grain, const std::vector<ClumpSphere>& spheres,
                            const openvdb::FloatGrid& clumpGrid, double density, double epsilonVoxels = 1.5);

}  // namespace lsgrain
