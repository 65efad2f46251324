// libFuzzer target: a grading-limits CSV (study --grading) through readGrading, and back to CSV.
// lsgrain::Error is a clean refusal; any other exception, a crash or a leak is a finding.
#include "fuzz_common.h"

#include "lsgrain/error.h"
#include "lsgrain/study/grading.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::writeInput(data, size, "grading.csv");
    try {
        lsgrain::gradingCsv(lsgrain::readGrading(path));
    } catch (const lsgrain::Error&) {
    }
    return 0;
}
