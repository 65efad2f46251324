// seedMeanRow: one level of a study with seeds (study.seeds): its runs' levels.csv rows (one per
// specimen seed, level_table.h's levelRow with a "seed" column) joined into the level's row.
// A column equal in every run (the level, its shape set) is copied; any other is the mean over
// the runs; the quantities of seedStatisticColumns() gain "_sd" (the sample standard deviation)
// and "_ci95" (the 95 % confidence half-width of the mean, t(0.975, n - 1) sd / sqrt(n); 0 for
// one run) right after them; "seed" becomes "seeds", the number of runs.
// Throws lsgrain::Error for no runs or runs whose columns differ.
#pragma once
#include "lsgrain/study/level_table.h"

#include <string>
#include <vector>

namespace lsgrain {

/// e0, e_c, phi_p, phi_c, (q/p)_c both ways, I_m,c both ways, the anisotropies and the coordination.
const std::vector<std::string>& seedStatisticColumns();

/// Student's t quantile t(0.975, df) for df >= 1 (tabulated to 30, then a Cornish-Fisher expansion, error < 1e-4).
double studentT975(int df);

TableRow seedMeanRow(const std::vector<TableRow>& runs);

}  // namespace lsgrain
