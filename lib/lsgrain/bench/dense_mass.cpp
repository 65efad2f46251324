#include "lsgrain/bench/dense_mass.h"

#include "lsgrain/levelset/heaviside.h"

namespace lsgrain {

double denseVolume(const openvdb::FloatGrid& grid, double eps)
{
    const auto bbox = grid.evalActiveVoxelBoundingBox();
    auto acc = grid.getConstAccessor();
    double s0 = 0, s1[3] = {0, 0, 0}, s2[6] = {0, 0, 0, 0, 0, 0};
    for (auto it = bbox.begin(); it; ++it) {
        const double w = heaviside(-double(acc.getValue(*it)), eps);
        if (w == 0.0) continue;
        const double x = (*it)[0], y = (*it)[1], z = (*it)[2];
        s0 += w;
        s1[0] += w * x, s1[1] += w * y, s1[2] += w * z;
        s2[0] += w * x * x, s2[1] += w * y * y, s2[2] += w * z * z;
        s2[3] += w * x * y, s2[4] += w * x * z, s2[5] += w * y * z;
    }
    const double g = grid.voxelSize()[0];
    volatile double keep = s1[0] + s1[1] + s1[2] + s2[0] + s2[1] + s2[2] + s2[3] + s2[4] + s2[5];  // the moments count as work
    (void)keep;
    return s0 * g * g * g;
}

}  // namespace lsgrain
