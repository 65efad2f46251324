// libFuzzer target: a .vdb file through readLevelSets (OpenVDB's reader, then our level-set
// checks), and a walk over every voxel of what it returns, as vdb2mesh and triaxial would.
// lsgrain::Error is a clean refusal; any other exception, a crash or a leak is a finding.
#include "fuzz_common.h"

#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::writeInput(data, size, "input.vdb");
    try {
        for (const auto& g : lsgrain::readLevelSets(path)) {
            double sum = 0;
            for (auto it = g->cbeginValueOn(); it; ++it) sum += double(*it);
            (void)sum;
        }
    } catch (const lsgrain::Error&) {
    }
    return 0;
}
