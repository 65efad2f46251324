// Abrasion tables: one row per particle and level; units in the CSV header and JSON keys.
// Written atomically.
#pragma once
#include "lsgrain/shape/shape_record.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lsgrain {

struct AbrasionRow {
    std::string particle;
    double targetPct = 0, massLossPct = 0, time = 0, b = 0;  ///< %, %, s, m^3/s
    std::int64_t steps = 0;
    ShapeRecord shape;
};

std::string abrasionCsv(const std::vector<AbrasionRow>& rows);
void writeAbrasionCsv(const std::string& path, const std::vector<AbrasionRow>& rows);
void writeAbrasionJson(const std::string& path, const std::vector<AbrasionRow>& rows);

}  // namespace lsgrain
