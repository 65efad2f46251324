// The shape benchmark's baseline: Appendix A.2-A.4 summed densely, as a dense script would.
#pragma once
#include <openvdb/openvdb.h>

namespace lsgrain {

/// Volume (m^3) from the dense A.2-A.4 sums (volume, first and second moments) over every voxel
/// of the active bounding box, one accessor lookup per voxel; eps is the Heaviside's half-width (m).
double denseVolume(const openvdb::FloatGrid& grid, double eps);

}  // namespace lsgrain
