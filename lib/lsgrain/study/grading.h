// readGrading: grading limits for the size-distribution figure (paper Fig. 1a), from a CSV file
// with the header `sieve_mm,lower_pct,upper_pct` and one row per sieve (mm, % passing), sieves
// strictly increasing, 0 <= lower <= upper <= 100. Throws lsgrain::Error "<path>: <problem>".
#pragma once
#include <string>
#include <vector>

namespace lsgrain {

struct GradingLimit {
    double sieveMm = 0, lowerPct = 0, upperPct = 0;
};

std::vector<GradingLimit> readGrading(const std::string& path);
/// The same limits as CSV text (the header above), for copying into a study's output.
std::string gradingCsv(const std::vector<GradingLimit>& limits);

}  // namespace lsgrain
