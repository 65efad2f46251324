// The study's per-level table (paper section 5): one row per abrasion level, joined from that
// level's run folder (summary.json, timeseries.csv, analysis/summary.json) and its shape set.
// Column names carry their units; the critical state is the mean over shear rows with
// eps1 >= critStrain (the same definition as summary.json and analysis/summary.json).
#pragma once
#include "lsgrain/critical_state.h"

#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

using TableRow = std::vector<std::pair<std::string, double>>;

/// Shape statistics of one level's shape set (every .vdb file's grid named `grid`), m and deg.
struct ShapeSetStats {
    int shapes = 0;
    double massLossPct = 0;                  ///< mean measured mass loss, %
    double alphaMean = 0, alphaSd = 0;       ///< alpha_p, deg (Eq. 1)
    double flakinessMean = 0, flakinessSd = 0, elongationMean = 0, elongationSd = 0;
    double dMax = 0;                         ///< largest intermediate axis I among the shapes (the sieve size), m, times `scales` where given (else before `scale`)
};
/// `scales` (optional, one per file): each shape's size factor, for D_max (the other statistics do not depend on size).
ShapeSetStats shapeSetStats(const std::vector<std::string>& vdbFiles, const std::string& grid, double density,
                            const std::vector<double>& scales = {});

/// The row of one level. Throws lsgrain::Error naming the file when a summary is missing or
/// lacks a value.
TableRow levelRow(double levelPct, const ShapeSetStats& shapes, double scale, const std::string& runDir, double critStrain = kCriticalStateStrain);

std::string tableCsv(const std::vector<TableRow>& rows);
std::string tableJson(const std::vector<TableRow>& rows);

}  // namespace lsgrain
