#include "lsgrain/study/seed_statistics.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

const std::vector<std::string>& seedStatisticColumns()
{
    static const std::vector<std::string> c = {"e0", "e_c", "phi_p_deg", "phi_c_deg", "q_over_p_c_with_walls", "q_over_p_c_bodies", "I_m_c", "I_m_c_mean_of_ratios",
                                               "a_c_c", "a_n_c", "a_t_c", "a_cf_c", "a_s_c", "coordination_c"};
    return c;
}

double studentT975(int df)
{
    static const double t[] = {12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139,
                               2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963,
                               2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272};
    if (df < 1) throw Error("Student's t: needs at least 1 degree of freedom");
    if (df <= 30) return t[df - 1];
    const double z = 1.959963985, n = df;
    return z + (z * z * z + z) / (4 * n) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * n * n);
}

TableRow seedMeanRow(const std::vector<TableRow>& runs)
{
    if (runs.empty()) throw Error("seed statistics: no runs");
    for (const TableRow& r : runs) {
        bool same = r.size() == runs[0].size();
        for (std::size_t k = 0; same && k < r.size(); ++k) same = r[k].first == runs[0][k].first;
        if (!same) throw Error("seed statistics: the runs' tables have different columns (a run from another build or config?)");
    }
    const double n = double(runs.size());
    const auto& stats = seedStatisticColumns();
    TableRow out;
    for (std::size_t k = 0; k < runs[0].size(); ++k) {
        const std::string& name = runs[0][k].first;
        if (name == "seed") {
            out.push_back({"seeds", n});
            continue;
        }
        bool equal = true;
        double mean = 0;
        for (const TableRow& r : runs) equal = equal && r[k].second == runs[0][k].second, mean += r[k].second;
        mean = equal ? runs[0][k].second : mean / n;
        out.push_back({name, mean});
        if (std::find(stats.begin(), stats.end(), name) == stats.end()) continue;
        double ss = 0;
        for (const TableRow& r : runs) ss += (r[k].second - mean) * (r[k].second - mean);
        const double sd = runs.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
        out.push_back({name + "_sd", sd});
        out.push_back({name + "_ci95", runs.size() > 1 ? studentT975(int(runs.size()) - 1) * sd / std::sqrt(n) : 0.0});
    }
    return out;
}

}  // namespace lsgrain
