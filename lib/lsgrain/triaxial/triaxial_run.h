// TriaxialRun: the paper's numerical experiment (section 4.2, Eq. 7) on the LS-DEM engine.
// Stages: specimen (random loose packing in a cube of six walls), isotropic compression
// (mu = 0, servo walls to sigma_0 until E_k < ratio kn D50^2 per particle and every wall within
// the tolerance), drained true-triaxial shear (mu_p, top wall at a constant axial strain rate,
// lateral walls at sigma_0 by servo) to the final axial strain. Writes into the run folder:
//   timeseries.csv  a row every `output.every` steps, appended and flushed (a kill loses nothing);
//   summary.json    e0, stresses at the end of compression, peak and critical-state values;
//   vtk/*.vtp,pvd   snapshots (dem/vtk_snapshots.h);
//   checkpoint.bin  written atomically every `output.checkpoint_every` steps and on a stop, with a
//                   checksum and the config it ran (checkpoint_guard.h);
// and resumes from the checkpoint bit-identically. Units: SI.
#pragma once
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"
#include "lsgrain/progress.h"
#include "lsgrain/triaxial/run_estimate.h"
#include "lsgrain/triaxial/triaxial_engine.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_result.h"
#include "lsgrain/triaxial_stage.h"

#include <functional>
#include <memory>
#include <string>

namespace lsgrain {

struct TriaxialStatus {
    TriaxialStage stage = TriaxialStage::Compression;
    long steps = 0;
    double axialStrain = 0;     ///< epsilon_1
    double meanStress = 0;      ///< p, Pa (Love-Weber, Eq. 7)
    double stepsPerSecond = 0;
    double remainingSeconds = -1;  ///< wall-clock estimate, -1 when unknown
};

/// The set-up's extras beside its Callbacks: the estimate, and the memory to check it against.
struct TriaxialSetup {
    std::function<void(const TriaxialEstimate&)> estimate;  ///< once, before the specimen is placed (not on resume)
    double availableMemoryBytes = 0;                       ///< 0: MemAvailable (run_estimate.h)
    /// Steps the bodies in another engine (LIGGGHTS over MPI: liggghts/liggghts_engine.h); null:
    /// our Simulation. The protocol, outputs and checkpoint are the same.
    std::shared_ptr<TriaxialEngine> engine;
};

class TriaxialRun {
public:
    /// Builds the specimen (or, with resume, restores the checkpoint in `dir`). Every check that can
    /// fail runs before the run folder or any file is created: the config's shapes, the
    /// run folder (not a file, writable), the memory estimate, the time step's stability and initial
    /// overlaps; on resume the checkpoint's checksum and config (checkpoint_guard.h). Throws
    /// lsgrain::Error naming the file or folder; filesystem errors and std::bad_alloc come as one too.
    /// Progress while placing ("placing", done of total "bodies", every 1000); a stop there throws
    /// Interrupted with nothing written.
    TriaxialRun(const TriaxialConfig& config, std::string dir, bool resume, const Callbacks& callbacks = {},
                const TriaxialSetup& setup = {});
    ~TriaxialRun();

    /// Runs until done. Progress every 100 steps ("compression" in "steps", then "shear", done of
    /// total in "% axial strain", with the time left; status() has the details). A stop writes a
    /// checkpoint and throws Interrupted; a TriaxialRun with resume continues it bit-identically.
    /// These callbacks (warn included) serve the run; the constructor's served the set-up.
    void run(const Callbacks& callbacks = {});

    const Simulation& simulation() const;
    const TriaxialStatus& status() const;
    /// What the run measured so far: the values of its summary.json.
    TriaxialResult result() const;

private:
    void runSteps();
    void runEngineSteps();
    struct Impl;
    std::unique_ptr<Impl> m_;
};

}  // namespace lsgrain
