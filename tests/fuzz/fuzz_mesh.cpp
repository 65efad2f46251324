// libFuzzer target: a mesh file through loadMesh (read + repair), as every mesh command reads a
// scan. The extension (LSGRAIN_FUZZ_EXT: ".ply", ".stl", ".obj" or ".off") picks the format.
// lsgrain::Error is a clean refusal; any other exception, a crash or a leak is a finding.
#include "fuzz_common.h"

#include "lsgrain/error.h"
#include "lsgrain/mesh/load_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::writeInput(data, size, "input" LSGRAIN_FUZZ_EXT);
    try {
        lsgrain::loadMesh(path);
    } catch (const lsgrain::Error&) {
    }
    return 0;
}
