// boundaryCost: the LS-DEM step cost of a periodic cell against six servo walls on the same
// specimen: one triaxial config run twice from the same loose packing (bodies, seed, law and dt),
// `skip` steps untimed (the loose start) then `steps` timed, in a box of walls and as a periodic cell
// (docs/triaxial.md "Periodic cell"), each in a scratch folder under `scratch`. Units: s.
#pragma once
#include "lsgrain/triaxial/triaxial_config.h"

#include <string>

namespace lsgrain {

struct BoundaryCostRun {
    long steps = 0;
    double seconds = 0;             ///< the timed steps (the set-up and first forces not counted)
    double particleStepsPerS = 0;
    double contactsPerBody = 0;     ///< touching contacts per body at the end, walls included
    double samplesPerStep = 0;      ///< node samples in the last force pass
    double buildsPerStep = 0;       ///< node-list rebuilds in the last force pass
};

struct BoundaryCost {
    BoundaryCostRun walls, periodic;
    double ratio() const { return periodic.particleStepsPerS > 0 ? walls.particleStepsPerS / periodic.particleStepsPerS : 0; }  ///< cost periodic / walls
};

/// Throws lsgrain::Error for a config either boundary refuses (the shear's strain is set to 0.1 for
/// the periodic size check: only compression runs).
BoundaryCost boundaryCost(const TriaxialConfig& config, long skip, long steps, const std::string& scratch);

}  // namespace lsgrain
