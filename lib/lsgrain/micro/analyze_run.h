// analyzeRun: the micromechanics of a triaxial run folder (paper section 5; `lsgrain analyze`),
// from its contact snapshots (RUN/contacts/contacts_STEP.bin, micro/contact_snapshot.h), while
// the run goes on or after it ended. Writes, staged in a hidden folder and renamed together into
// `out` (default RUN/analysis):
//   micro_snapshots.csv    every measure per snapshot (micro/micro_measures.h; units in names)
//   normals.csv            contact-normal density per snapshot on 9 x 12 equal-area bins of the
//                          upper hemisphere (n and -n folded; 1 = isotropic)
//   summary.json           critical-state means (stage 1, eps1 >= critStrain) of every measure
//   force_chains_STEP.vtp  (+ force_chains.pvd) segments centroid -> contact point (Fig. 16)
#pragma once
#include "lsgrain/critical_state.h"
#include "lsgrain/progress.h"

#include <functional>
#include <string>

namespace lsgrain {

struct AnalyzeOptions {
    std::string out;           ///< "" = RUN/analysis
    bool vtk = true;           ///< force-chain .vtp files
    double critStrain = kCriticalStateStrain;  ///< critical state: mean over eps1 >= this (as the run's summary)
};

struct AnalyzeResult {
    int snapshots = 0, critical = 0;  ///< snapshots read; of them in the critical state
    std::string out;
};

/// Throws lsgrain::Error naming the folder or file: no snapshots, a snapshot of another
/// version, truncated or inconsistent. Nothing is written then. Progress per snapshot
/// ("analysis", done of total "snapshots"); a stop throws Interrupted, nothing written.
AnalyzeResult analyzeRun(const std::string& runDir, const AnalyzeOptions& o = {}, const Callbacks& callbacks = {});

}  // namespace lsgrain
