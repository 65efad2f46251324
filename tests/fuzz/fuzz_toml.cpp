// libFuzzer target: a triaxial config (TOML) through readTriaxialConfig.
// lsgrain::Error is a clean refusal; any other exception, a crash or a leak is a finding.
#include "fuzz_common.h"

#include "lsgrain/error.h"
#include "lsgrain/triaxial/triaxial_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::writeInput(data, size, "config.toml");
    try {
        lsgrain::readTriaxialConfig(path);
    } catch (const lsgrain::Error&) {
    }
    return 0;
}
