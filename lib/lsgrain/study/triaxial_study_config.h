// TriaxialStudyConfig: the paper's study (section 5) from one TOML file: every section
// of a triaxial config (triaxial_config.h; [shapes] names the fresh shape set) plus [study]:
//   levels    = [0, 2.5, 5, 10, 20, 30]   abrasion levels A_l, % (0 = fresh), increasing
//   abrasion  = "abraded"                 optional: an `lsgrain abrade` output folder to reuse
//                                         (relative to the config; every level's grid must be there)
//   cfl, redistance_every                 optional Firey-flow settings (abrasion.md), when abrading here
//   breakage  = true                      optional: every level's run breaks grains by the config's
//                                         [breakage] table (which must then say enabled = true; a
//                                         [breakage] enabled without it is refused); levels.csv gains
//                                         broken grains, fines, B_g and B_r
//   seeds     = [1, 2, 3]                 optional: every level runs once per specimen seed, in
//                                         DIR/A20.0/seed_1, ... (without it: once, with [specimen]
//                                         seed, in DIR/A20.0); levels.csv then holds each level's mean
//                                         over the seeds with s.d. and 95 % half-widths, runs.csv
//                                         every run's own row (study/seed_statistics.h)
//   levels_at_once = 2                    optional: levels (or level-seed runs) side by side, the threads shared
//                                         (default 1: in turn, each on every thread; faster for small
//                                         specimens, docs/study_triaxial.md); results do not change
// Errors: lsgrain::Error "FILE: study.KEY: problem"; also refused, since the study would not use
// them as written: shapes.grid (the study names each level's grid), study.cfl and
// study.redistance_every or shapes.units and shapes.resolution with study.abrasion (nothing is
// abraded), and shear.axial_strain below the critical-state window (eps1 >= 0.4).
#pragma once
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/defaults.h"
#include "lsgrain/triaxial/triaxial_config.h"

#include <string>
#include <vector>

namespace lsgrain {

/// 0 (the fresh shapes) followed by `levelsPct`.
inline std::vector<double> withFresh(const std::vector<double>& levelsPct)
{
    std::vector<double> v{0};
    v.insert(v.end(), levelsPct.begin(), levelsPct.end());
    return v;
}

struct TriaxialStudyConfig {
    TriaxialConfig triaxial;                              ///< protocol and the fresh shape set
    std::vector<double> levelsPct = withFresh(kDefaultLevelsPct); ///< A_l, %
    std::string abrasionDir;                              ///< "" = abrade the [shapes] set in the study folder
    FireyOptions flow;                                    ///< when abrading here
    int levelsAtOnce = 1;                                 ///< levels side by side (threads shared)
    bool breakage = false;                                ///< study.breakage: levels with [breakage]
    std::vector<unsigned> seeds;                          ///< study.seeds: specimen seeds per level (empty: [specimen] seed, one run)
};

/// Throws lsgrain::Error unless each level lies in [0, 100), they increase strictly and their
/// names (A05.0, to 0.1 %) differ.
void validateStudyLevels(const std::vector<double>& levelsPct);

TriaxialStudyConfig readTriaxialStudyConfig(const std::string& path);

/// The keys of [study], the parser's own list (triaxialConfigKeys() holds the other tables').
const std::vector<std::string>& triaxialStudyKeys();

/// Throws lsgrain::Error "FILE: shear.axial_strain: ..." unless the shear reaches the critical-state window.
void checkStudyShear(const TriaxialConfig& c);

/// The study's effective config: the triaxial tables (effective_config.h, the fresh shape set)
/// and [study] with every value it uses, defaults included; reads back as a study config.
std::string effectiveStudyConfigToml(const TriaxialStudyConfig& s);

}  // namespace lsgrain
