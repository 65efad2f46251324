// estimateStudy: a triaxial study's cost before it runs (`lsgrain study triaxial CONFIG --estimate`).
// The fresh shape set is loaded as the runs load it and estimated as one run (triaxial/run_estimate.h:
// dt, shear steps, wall time on this machine's threads); each abraded level's dt is the fresh one
// times sqrt(1 - A_l/100) (its lightest body has lost that fraction of its mass, dt ~ sqrt(m)), and
// every level runs once per seed. The isotropic compression is not included (its step count depends
// on the packing). Units: s.
#pragma once
#include "lsgrain/study/triaxial_study_config.h"
#include "lsgrain/triaxial/run_estimate.h"

#include <vector>

namespace lsgrain {

struct StudyEstimateRun {
    double levelPct = 0;
    unsigned seed = 0;
    double dt = 0;            ///< s
    double shearSteps = 0;
    double shearSeconds = 0;  ///< wall clock on the estimate's threads
};

struct StudyEstimate {
    TriaxialEstimate fresh;          ///< the fresh set as one run (memory, dt, threads)
    std::vector<StudyEstimateRun> runs;
    double shearSteps = 0, shearSeconds = 0;  ///< summed over the runs
};

StudyEstimate estimateStudy(const TriaxialStudyConfig& config, double availableBytes);

}  // namespace lsgrain
