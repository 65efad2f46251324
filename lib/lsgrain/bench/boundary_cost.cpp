#include "lsgrain/bench/boundary_cost.h"

#include "lsgrain/bench/stopwatch.h"
#include "lsgrain/error.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <filesystem>

namespace lsgrain {
namespace {

BoundaryCostRun timedRun(TriaxialConfig c, long skip, long steps, const std::string& dir)
{
    c.axialStrain = 0.1;  // compression only; a short shear keeps a small cell legal
    c.outputEvery = c.checkpointEvery = 1000000000L;
    c.vtkEvery = 0, c.contactsEvery = 0;
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    if (skip > 0) {  // untimed: the loose packing's first steps, to a checkpoint the timed part resumes
        TriaxialRun first(c, dir, false);
        Callbacks cb;
        cb.stop = [&] { return first.simulation().steps() >= skip; };
        try {
            first.run(cb);
        } catch (const Interrupted&) {
        }
    }
    TriaxialRun run(c, dir, skip > 0);
    const long s0 = run.status().steps;
    Callbacks cb;
    cb.stop = [&] { return run.simulation().steps() - s0 >= steps; };
    Stopwatch clock;
    try {
        run.run(cb);
    } catch (const Interrupted&) {  // the step count reached
    }
    BoundaryCostRun r;
    r.seconds = clock.seconds();
    r.steps = run.simulation().steps() - s0;
    const double n = double(run.simulation().bodies().size());
    r.particleStepsPerS = r.seconds > 0 ? n * double(r.steps) / r.seconds : 0;
    r.contactsPerBody = double(run.simulation().contacts().size()) / n;
    r.samplesPerStep = double(run.simulation().nodeSamples());
    r.buildsPerStep = double(run.simulation().nodeListBuilds());
    std::filesystem::remove_all(dir, ec);
    return r;
}

}  // namespace

BoundaryCost boundaryCost(const TriaxialConfig& config, long skip, long steps, const std::string& scratch)
{
    if (steps < 1) throw Error("boundary cost: steps must be positive");
    BoundaryCost b;
    TriaxialConfig c = config;
    c.boundary = TriaxialBoundary::Walls;
    b.walls = timedRun(c, skip, steps, scratch + "/walls");
    c.boundary = TriaxialBoundary::Periodic;
    c.wallFriction = 0;
    b.periodic = timedRun(c, skip, steps, scratch + "/periodic");
    return b;
}

}  // namespace lsgrain
