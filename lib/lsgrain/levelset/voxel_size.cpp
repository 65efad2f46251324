#include "lsgrain/levelset/voxel_size.h"

#include "lsgrain/error.h"

#include <cmath>

namespace lsgrain {

void validateVoxelSize(double h, const std::string& context)
{
    const std::string where = context.empty() ? std::string() : context + ": ";
    if (!std::isfinite(h) || !(h > 0.0)) throw Error(where + "voxel size " + num(h) + " m is not a positive number");
    if (h < kMinVoxelSize)
        throw Error(where + "voxel size " + num(h) + " m is below the smallest OpenVDB supports (" + num(kMinVoxelSize) +
                    " m): lower the resolution or check the units");
    if (h > kMaxVoxelSize)
        throw Error(where + "voxel size " + num(h) + " m is above the largest for a particle (" + num(kMaxVoxelSize) +
                    " m): check the units");
}

}  // namespace lsgrain
