// shapeRecordJson: one particle's measures as a JSON object, units in the keys (shared by the
// shape and abrasion tables). Internal: not installed (it includes nlohmann-json).
#pragma once
#include "lsgrain/shape/shape_record.h"

#include <nlohmann/json.hpp>

namespace lsgrain {

nlohmann::json shapeRecordJson(const ShapeRecord& r);

}  // namespace lsgrain
