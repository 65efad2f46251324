// Checks a triaxial run makes before it writes anything: the run folder (not a file, its
// nearest existing parent writable) and an up-front estimate of the memory and time a config needs,
// compared with the machine's available memory. Units: bytes, s.
#pragma once
#include "lsgrain/dem/shape.h"
#include "lsgrain/triaxial/triaxial_config.h"

#include <memory>
#include <string>
#include <vector>

namespace lsgrain {

struct TriaxialEstimate {
    std::size_t bodies = 0;
    double stateBytes = 0;     ///< bodies, contacts, node lists, contact snapshots
    double snapshotBytes = 0;  ///< the largest VTK file (every body's surface mesh) while it is written
    double shapeBytes = 0;     ///< level sets, nodes, meshes of the shapes, and the program itself
    double memoryBytes() const { return stateBytes + snapshotBytes + shapeBytes; }
    double availableBytes = 0; ///< MemAvailable (or the caller's figure)
    double dt = 0;             ///< s, as the simulation will choose it
    double shearSteps = 0;     ///< axial_strain / (strain_rate dt)
    int threads = 1;
    double shearSeconds = 0;   ///< wall clock for the shear alone (compression adds to it)
};

/// Memory (bytes) the OS can give now: MemAvailable of /proc/meminfo, else free pages (sysconf).
double availableMemoryBytes();

/// The estimate for `config` with its loaded shapes and the shape of each body. The time uses the
/// measured ~6 us per particle-step per 1,000 nodes on 2 threads (docs/triaxial.md, Performance),
/// scaled by the thread count.
TriaxialEstimate estimateTriaxialRun(const TriaxialConfig& config, const std::vector<std::shared_ptr<const Shape>>& shapes,
                                     const std::vector<int>& shapeOfBody, double availableBytes);

/// "48 bodies: ~120 MB of 22 GB available; dt 1.2e-05 s, shear ~46,000 steps, ~12 s on 2 threads".
std::string describe(const TriaxialEstimate& e);

/// Throws lsgrain::Error "CONFIG: N bodies need ~X GB ..., Y GB available" when the estimate does not fit.
void checkMemory(const TriaxialEstimate& e, const TriaxialConfig& config);

/// Throws lsgrain::Error naming `dir` when it is a file, lies under a file, or cannot be created or
/// written (its nearest existing parent is not writable), and, unless `resume`, when it holds a run
/// (a checkpoint.bin). Creates nothing.
void checkRunFolder(const std::string& dir, bool resume);

}  // namespace lsgrain
