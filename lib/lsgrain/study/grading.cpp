#include "lsgrain/study/grading.h"

#include "lsgrain/error.h"
#include "lsgrain/io/input_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace lsgrain {

std::vector<GradingLimit> readGrading(const std::string& path)
{
    checkInputFile(path);
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read grading file");
    std::string line;
    if (!std::getline(in, line) || line.rfind("sieve_mm,lower_pct,upper_pct", 0) != 0)
        throw Error(path + ": grading file must start with the header sieve_mm,lower_pct,upper_pct");
    std::vector<GradingLimit> out;
    int row = 1;
    while (std::getline(in, line)) {
        ++row;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::istringstream s(line);
        GradingLimit g;
        char c1 = 0, c2 = 0;
        if (!(s >> g.sieveMm >> c1 >> g.lowerPct >> c2 >> g.upperPct) || c1 != ',' || c2 != ',')
            throw Error(path + ": line " + std::to_string(row) + " is not three comma-separated numbers");
        if (!(std::isfinite(g.sieveMm) && g.sieveMm > 0))
            throw Error(path + ": line " + std::to_string(row) + ": sieve size must be positive (mm)");
        if (!(g.lowerPct >= 0 && g.lowerPct <= g.upperPct && g.upperPct <= 100))
            throw Error(path + ": line " + std::to_string(row) + ": need 0 <= lower_pct <= upper_pct <= 100");
        if (!out.empty() && !(g.sieveMm > out.back().sieveMm))
            throw Error(path + ": line " + std::to_string(row) + ": sieve sizes must increase");
        out.push_back(g);
    }
    if (out.empty()) throw Error(path + ": grading file has no rows");
    return out;
}

std::string gradingCsv(const std::vector<GradingLimit>& limits)
{
    std::ostringstream s;
    s.precision(10);
    s << "sieve_mm,lower_pct,upper_pct\n";
    for (const auto& g : limits) s << g.sieveMm << "," << g.lowerPct << "," << g.upperPct << "\n";
    return s.str();
}

}  // namespace lsgrain
