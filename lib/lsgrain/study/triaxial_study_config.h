// TriaxialStudyConfig: the paper's study (section 5) from one TOML file: every section
// of a triaxial config (triaxial_config.h; [shapes] names the fresh shape set) plus [study]:
//   levels    = [0, 2.5, 5, 10, 20, 30]   abrasion levels A_l, % (0 = fresh), increasing
//   abrasion  = "abraded"                 optional: an `lsgrain abrade` output folder to reuse
//                                         (relative to the config; every level's grid must be there)
//   cfl, redistance_every                 optional Firey-flow settings (abrasion.md), when abrading here
//   levels_at_once = 2                    optional: levels run side by side, the threads shared
//                                         (default 1: in turn, each on every thread; faster for small
//                                         specimens, docs/study_triaxial.md); results do not change
// Errors: lsgrain::Error "FILE: study.KEY: problem".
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
};

/// Throws lsgrain::Error unless each level lies in [0, 100), they increase strictly and their
/// names (A05.0, to 0.1 %) differ.
void validateStudyLevels(const std::vector<double>& levelsPct);

TriaxialStudyConfig readTriaxialStudyConfig(const std::string& path);

}  // namespace lsgrain
