// writeAbrasionOutputs: measure every level of one particle and write, in `dir`:
//   <stem>.vdb             every level as a named level-set grid (A00.0, A02.5, ...)
//   <stem>_<level>.<fmt>   zero surface of each level (fmt: stl, obj or ply)
//   <stem>_levels.csv/json shape indices per level (units in the header/keys)
// All files are first written to a hidden staging folder and renamed into place at the end, so an
// error or interrupt leaves none of them. Returns the table rows.
#pragma once
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/io/abrasion_table.h"

#include <string>
#include <vector>

namespace lsgrain {

std::vector<AbrasionRow> writeAbrasionOutputs(const std::string& dir, const std::string& stem,
                                              const std::vector<AbrasionLevel>& levels,
                                              const std::string& meshFormat, double density);

}  // namespace lsgrain
