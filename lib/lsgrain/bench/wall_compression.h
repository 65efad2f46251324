// The DEM benchmark: a wall compression of YADE's dense superellipsoid packings
// (../shared/bench/yade/states), its stage B: particles at rest, gravity, six walls moving in at
// constant speed so that the solid fraction goes 0.50 -> 0.58 over the run, kn = ks = 4e6 N/m,
// mu = 0.5, local damping 0.2, dt = 0.2 sqrt(m/kn) (node and traction laws: a quarter of the
// stability limit of the packing's stiffest body at the start, Simulation::stableTimeStep). The shape is YADE's superellipsoid
// (half-extents D/2 (1, 0.8, 0.6), epsilons 0.5, D = 0.01 m) on a D/50 grid; the contact law the
// linear one, on the deepest node (the analogue of YADE's ScGeom + CundallStrack) by default.
// YADE's own LS-DEM runs the same packing and protocol (bench/yade/yade_lsdem_bench.py).
// Units: SI.
#pragma once
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"

#include <memory>
#include <string>

namespace lsgrain {

struct WallCompressionOptions {
    int n = 100;            ///< packing: 100, 500 or 1000 particles
    int steps = 300;        ///< the compression spans them at the deepest law's dt (a smaller dt: proportionally more)
    int threads = 1;        ///< for yade -j (ours: the caller's TBB limit)
    int nodes = 2000;       ///< surface nodes per shape
    double margin = 1;      ///< node-list margin, voxels
    std::string shared = "../shared";  ///< the folder holding bench/yade
    LinearLawParams::Mode mode = LinearLawParams::Mode::deepest;
    bool oneDirection = false;  ///< one body's nodes per pair (YADE's rule)
    int relaxSteps = 1000;      ///< node and traction laws: steps relaxing the packing first (walls still, damping 0.9)
};

/// The packing, shape and simulation, ready to run.
struct WallCompression {
    std::string state;  ///< the packing's CSV (absolute path)
    std::shared_ptr<const Shape> shape;
    std::unique_ptr<Simulation> sim;
    std::size_t activeVoxels = 0;
    double gridMb = 0;          ///< the shape's grid
    double shapeSeconds = 0;    ///< building the shape
    double shapeRssMb = 0;      ///< resident memory the shape added
    double rssAfterShapeMb = 0;
    double yadeVolume = 0;      ///< m^3, a particle's volume in YADE's packing
    double dt = 0, wallSpeed = 0, L0 = 0, Lend = 0;  ///< s, m/s, m (box side at the start and end)
    long steps = 0;             ///< timed steps: WallCompressionOptions::steps x ruleDt / dt
    double ruleDt = 0;          ///< s, 0.2 sqrt(m/kn): the deepest law's dt (an upper bound for the others)
    double stableDt = 0;        ///< s, node and traction laws: the packing's stability limit at the start (dt is a quarter)
};

/// Reads the packing and builds the rest; throws lsgrain::Error naming a missing or bad state file.
WallCompression prepareWallCompression(const WallCompressionOptions& o);

struct WallCompressionRun {
    double seconds = 0;                 ///< the timed steps
    double particleStepsPerS = 0;
    double samplesPerStep = 0, buildsPerStep = 0;  ///< node samples, node-list builds
    long pairChecks = 0;                ///< last pass
    int contactsPP = 0, contactsPW = 0; ///< at the end: body-body, body-wall
    int oneSided = 0;                   ///< body-body contacts seen from one body's nodes only
    int shallow = 0;                    ///< body-body contacts overlapping less than 5e-4 D
    double meanOverlapOverD = 0, maxOverlapOverD = 0;
    double stateKbPerBody = 0;          ///< Simulation::memoryBytes per body
    double rssBodiesMb = 0;             ///< resident memory added since the shape (bodies, contacts)
    double peakRssMb = 0;
};

/// The initial forces, then o.steps timed steps, then the end state's contact statistics.
WallCompressionRun runWallCompression(WallCompression& w, const WallCompressionOptions& o);

/// YADE's RESULT line.
struct YadeWallCompression {
    double msPerStep = 0, particleStepsPerS = 0, meanOverlapOverD = 0, maxOverlapOverD = 0, peakRssMb = 0;
    int contactsPP = 0, contactsPW = 0;
};

/// True when `yade` is on the PATH.
bool yadeAvailable();
/// Runs YADE on the same packing in a temporary folder (removed after a result); a failed yade is
/// a warning, no RESULT line an lsgrain::Error naming its log.
YadeWallCompression runYadeWallCompression(const WallCompressionOptions& o, const std::string& state, const WarningSink& warnings);

}  // namespace lsgrain
