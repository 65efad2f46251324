#include "lsgrain/clumps/clump_fidelity.h"

#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/shape/measure_level_set.h"

#include <cmath>
#include <limits>
#include <tbb/parallel_reduce.h>

namespace lsgrain {
namespace {

double largestGap(const Mesh& surface, const std::vector<ClumpSphere>& spheres)
{
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, surface.vertices.size()), 0.0,
        [&](const tbb::blocked_range<std::size_t>& r, double m) {
            for (std::size_t n = r.begin(); n != r.end(); ++n) {
                const Eigen::Vector3d p = surface.vertices[n].cast<double>();
                double d = std::numeric_limits<double>::max();
                for (const auto& s : spheres) d = std::min(d, (p - s.centre).norm() - s.radius);
                m = std::max(m, d);
            }
            return m;
        },
        [](double a, double b) { return std::max(a, b); });  // max: exact in any order
}

}  // namespace

ClumpFidelity clumpFidelity(const openvdb::FloatGrid& grain, const std::vector<ClumpSphere>& spheres,
                            const openvdb::FloatGrid& clumpGrid, double density, double eps)
{
    ClumpFidelity f;
    const ShapeRecord g = measureLevelSet(grain, density, eps);
    const ShapeRecord c = measureLevelSet(clumpGrid, density, eps);
    f.grain = g.mass;
    f.clump = c.mass;
    f.alphaGrainDeg = g.indices.alphaPDeg;
    f.alphaClumpDeg = c.indices.alphaPDeg;
    f.volumeError = c.mass.volume / g.mass.volume - 1.0;
    for (int a = 0; a < 3; ++a)
        f.inertiaError = std::max(f.inertiaError, std::abs(c.mass.principalMoments[a] / g.mass.principalMoments[a] - 1.0));
    f.alphaErrorDeg = f.alphaClumpDeg - f.alphaGrainDeg;
    f.surfaceError = std::max(0.0, largestGap(levelSetToMesh(grain), spheres));
    return f;
}

}  // namespace lsgrain
