#include "lsgrain/bench/abrasion_bench.h"
#include "lsgrain/bench/stopwatch.h"

#include "lsgrain/levelset/grid_mass.h"

#include <openvdb/tools/SignedFloodFill.h>

#include <algorithm>
#include <cmath>

namespace lsgrain {

openvdb::FloatGrid::Ptr roundedCubeLevelSet(double halfWidth)
{
    const double r = 0.15, a = 1 - 2 * r;
    const double V = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3 * M_PI * r * r * r;
    const double dx = std::cbrt(6 * V / M_PI) / 50;
    const int n = int(std::ceil(1.0 / dx)) + 1 + 8;
    const double c = 0.5 * (n - 1) * dx;
    openvdb::initialize();
    auto g = openvdb::FloatGrid::create(float(halfWidth * dx));
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = g->getAccessor();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const double p[3] = {i * dx - c, j * dx - c, k * dx - c};
                double q[3], o = 0, m = -1e9;
                for (int d = 0; d < 3; ++d) {
                    q[d] = std::abs(p[d]) - (0.5 - r);
                    o += std::max(q[d], 0.0) * std::max(q[d], 0.0);
                    m = std::max(m, q[d]);
                }
                const double sd = std::sqrt(o) + std::min(m, 0.0) - r;
                if (std::abs(sd) < halfWidth * dx) acc.setValue(openvdb::Coord(i, j, k), float(sd));
            }
    openvdb::tools::signedFloodFill(g->tree());
    return g;
}

AbrasionBench benchAbrasion(const openvdb::FloatGrid& grid, const AbrasionOptions& options)
{
    AbrasionBench b;
    const Stopwatch clock;
    b.levels = abradeToLevels(grid, options);
    b.wallSeconds = clock.seconds();
    const double V0 = massProperties(grid, 1.0).volume;
    const double lossEnd = b.levels.back().massLossPct / 100.0;
    b.rateError = lossEnd * V0 / b.levels.back().time / (4.0 * M_PI * options.flow.b) - 1.0;
    return b;
}

}  // namespace lsgrain
