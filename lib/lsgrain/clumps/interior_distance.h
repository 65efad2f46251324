// interiorDistance: the signed distance of a narrow-band level set everywhere in its box, the
// interior filled (OpenVDB's levelSetRebuild: zero iso-surface, then meshToVolume with an
// unbounded interior band). Values in metres, negative inside; outside they are clamped at
// `outsideVoxels` voxels. The box is the grid's active voxels grown by `padVoxels`.
#pragma once
#include "lsgrain/clumps/dense_field.h"

namespace lsgrain {

DenseField interiorDistance(const openvdb::FloatGrid& grid, int padVoxels = 3, float outsideVoxels = 3.0f);

}  // namespace lsgrain
