// The run state of a triaxial run in its checkpoint: the RunState record, the VTK snapshot times
// and the simulation, inside checkpoint_guard's checked container (triaxial_run_impl.h).
#include "lsgrain/error.h"
#include "lsgrain/triaxial/checkpoint_guard.h"
#include "lsgrain/triaxial/triaxial_run_impl.h"

namespace lsgrain {

void TriaxialRun::Impl::checkpoint() const
{
    // An engine's checkpoint first: killed between the two, checkpoint.bin still names the
    // engine's previous one, which it keeps (triaxial_engine.h).
    if (setup.engine) setup.engine->save(dir);
    writeTriaxialCheckpoint(dir + "/checkpoint.bin", c, [this](std::ostream& f) {
        f.write(reinterpret_cast<const char*>(&st), sizeof st);
        const auto& t = vtk->times();
        const std::uint64_t n = t.size();
        f.write(reinterpret_cast<const char*>(&n), sizeof n);
        f.write(reinterpret_cast<const char*>(t.data()), std::streamsize(n * sizeof(double)));
        sim->save(f);
    });
}

/// The run state from a checked checkpoint stream (checkpoint_guard.h); returns the snapshot times.
std::vector<double> TriaxialRun::Impl::restore(std::istream& f)
{
    const std::string path = dir + "/checkpoint.bin";
    std::uint64_t n = 0;
    f.read(reinterpret_cast<char*>(&st), sizeof st);
    f.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!f || n > (1u << 30)) throw Error(path + ": truncated");
    std::vector<double> times(n);
    f.read(reinterpret_cast<char*>(times.data()), std::streamsize(n * sizeof(double)));
    try {
        sim->load(f);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    return times;
}

}  // namespace lsgrain
