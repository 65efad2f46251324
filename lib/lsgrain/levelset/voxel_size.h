// The voxel sizes a level-set grid may have, and the check every grid maker and reader runs.
#pragma once
#include <string>

namespace lsgrain {

/// Voxel sizes a particle grid may have, m. OpenVDB's transform refuses scales whose cube is
/// below 3e-15 (voxels under ~14.4 um: "Non-zero scale values required"); the upper end is
/// D_eq 1 km at the coarsest resolution (8 voxels per D_eq).
constexpr double kMinVoxelSize = 1.5e-5;
constexpr double kMaxVoxelSize = 125.0;

/// Throws lsgrain::Error "CONTEXT: voxel size H m is ..." unless kMinVoxelSize <= h <= kMaxVoxelSize.
/// The message says what to change (resolution or units).
void validateVoxelSize(double voxelSize, const std::string& context);

}  // namespace lsgrain
