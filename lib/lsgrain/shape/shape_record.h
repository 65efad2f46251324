// ShapeRecord: everything lsgrain measures on one particle (one row of `lsgrain shape`).
#pragma once
#include "lsgrain/levelset/mass_properties.h"
#include "lsgrain/shape/shape_indices.h"

#include <string>

namespace lsgrain {

struct ShapeRecord {
    std::string name;         ///< particle name (file stem or grid name)
    std::string source;       ///< input file
    int resolution = 0;       ///< D_eq / voxel (as built)
    double voxelSize = 0.0;   ///< m
    MassProperties mass;
    ShapeIndices indices;
};

}  // namespace lsgrain
