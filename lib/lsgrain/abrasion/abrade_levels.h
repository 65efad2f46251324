// abradeToLevels: run FireyFlow from a fresh particle and record its level set at each mass-loss
// level (section 3.1: A_l in {2.5, 5, 10, 20, 30} %). Each level is hit within `tolerancePct` by
// shortening the last step, then redistanced, and its mass loss re-measured with the Appendix
// integral (massProperties) against the fresh particle's. Grids are named "A02.5" etc. (level 0,
// the fresh particle, is "A00.0") and carry the input's metadata plus lsgrain_target_pct,
// lsgrain_mass_loss_pct, lsgrain_model_time_s (Firey model time, s at b), lsgrain_steps,
// lsgrain_b_m3_per_s, and lsgrain_deq_m of the level (the fresh D_eq times (1 - A)^(1/3)).
#pragma once
#include "lsgrain/abrasion/firey_flow.h"
#include "lsgrain/defaults.h"

#include <functional>
#include <string>
#include <vector>

namespace lsgrain {

struct AbrasionOptions {
    std::vector<double> levelsPct = kDefaultLevelsPct;  ///< mass-loss levels, %
    double tolerancePct = 0.01;  ///< landing tolerance of the stepping, % (absolute)
    FireyOptions flow;
};

struct AbrasionLevel {
    double targetPct = 0;       ///< requested level, %
    double massLossPct = 0;     ///< measured (Appendix mass after redistancing), %
    double time = 0;            ///< flow time, s
    std::int64_t steps = 0;
    openvdb::FloatGrid::Ptr grid;
    std::uint64_t voxelUpdates = 0;  ///< active-voxel updates of the flow so far
    std::int64_t redistancings = 0;  ///< redistancings of the flow so far
};

/// Throws lsgrain::Error unless every level lies in (0, 100), they increase strictly, and their
/// names (levelName, 0.1 %) differ from each other and from the fresh particle's A00.0.
void validateLevels(const std::vector<double>& levelsPct);

/// "A02.5" for 2.5 %.
std::string levelName(double pct);

/// Returns level 0 (the input) followed by one entry per level. Progress every step ("abrasion",
/// done of the last level in "% mass loss"); a stop throws Interrupted (progress.h).
std::vector<AbrasionLevel> abradeToLevels(const openvdb::FloatGrid& initial, const AbrasionOptions& options,
                                          const Callbacks& callbacks = {});

}  // namespace lsgrain
