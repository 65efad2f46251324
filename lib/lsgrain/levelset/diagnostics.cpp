#include "lsgrain/levelset/diagnostics.h"

#include "lsgrain/error.h"
#include "lsgrain/levelset/heaviside.h"

#include <openvdb/math/Stencils.h>

namespace lsgrain {

double symmetricDifferenceVolume(const openvdb::FloatGrid& a, const openvdb::FloatGrid& b)
{
    const double va = a.voxelSize()[0], vb = b.voxelSize()[0];
    if (std::abs(va - vb) > 1e-9 * va || !a.transform().isLinear() || !b.transform().isLinear())
        throw Error("symmetric difference needs grids on the same lattice");
    // Voxels where the inside/outside state can differ: the union of both bands.
    const double eps = 1.5 * a.voxelSize()[0];
    auto ca = a.getConstAccessor();
    auto cb = b.getConstAccessor();
    double count = 0.0;
    openvdb::BoolGrid mask(false);
    mask.topologyUnion(a);
    mask.topologyUnion(b);
    for (auto it = mask.tree().cbeginValueOn(); it; ++it) {
        const openvdb::CoordBBox box = it.getBoundingBox();
        for (auto c = box.begin(); c; ++c)
            count += std::abs(heaviside(-double(ca.getValue(*c)), eps) - heaviside(-double(cb.getValue(*c)), eps));
    }
    const double dx = a.voxelSize()[0];
    return count * dx * dx * dx;
}

double unitGradientFraction(const openvdb::FloatGrid& grid, double tol)
{
    const double dx = grid.voxelSize()[0];
    const double limit = grid.background() - dx;
    openvdb::math::GradStencil<openvdb::FloatGrid> st(grid);
    std::size_t n = 0, good = 0;
    for (auto it = grid.cbeginValueOn(); it; ++it) {
        if (std::abs(*it) >= limit) continue;
        st.moveTo(it);
        const double g = st.gradient().length();
        ++n;
        if (std::abs(g - 1.0) <= tol) ++good;
    }
    return n ? double(good) / double(n) : 0.0;
}

}  // namespace lsgrain
