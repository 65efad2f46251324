// Shape tables: one row per particle, every column with its unit in the header (CSV) or key (JSON).
// Written atomically.
#pragma once
#include "lsgrain/shape/shape_record.h"

#include <string>
#include <vector>

namespace lsgrain {

void writeShapeCsv(const std::string& path, const std::vector<ShapeRecord>& rows);
void writeShapeJson(const std::string& path, const std::vector<ShapeRecord>& rows);
/// The CSV text itself (header + rows), for printing to a terminal.
std::string shapeCsv(const std::vector<ShapeRecord>& rows);

}  // namespace lsgrain
