// libFuzzer target: a simulation checkpoint (Simulation::load, the body of a triaxial
// checkpoint.bin) into the simulation that fuzz_common.cpp builds, then two steps, as a resumed
// run would take. lsgrain::Error is a clean refusal; anything else is a finding.
#include "fuzz_common.h"

#include "lsgrain/error.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    auto sim = fuzz::checkpointSimulation(false);
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        sim->load(in);
        sim->step();
        sim->step();
    } catch (const lsgrain::Error&) {
    }
    return 0;
}
