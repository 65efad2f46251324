#include "lsgrain/levelset/grid_mass.h"

#include "lsgrain/error.h"
#include "lsgrain/levelset/heaviside.h"

#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>
#include <vector>

namespace lsgrain {
namespace {

/// Zeroth, first and second moments of the weights, in index units relative to a reference voxel.
struct Moments {
    double s0 = 0, s1[3] = {0, 0, 0}, s2[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

    void addPoint(double w, const double x[3])
    {
        s0 += w;
        for (int i = 0; i < 3; ++i) {
            s1[i] += w * x[i];
            for (int j = 0; j < 3; ++j) s2[i][j] += w * x[i] * x[j];
        }
    }
    void add(const Moments& o)
    {
        s0 += o.s0;
        for (int i = 0; i < 3; ++i) {
            s1[i] += o.s1[i];
            for (int j = 0; j < 3; ++j) s2[i][j] += o.s2[i][j];
        }
    }
};

/// Moments of a full box of unit-weight voxels [lo, hi] (inclusive), coordinates minus ref.
Moments boxMoments(const openvdb::Coord& lo, const openvdb::Coord& hi, const openvdb::Coord& ref)
{
    double n[3], m1[3], m2[3];  // per axis: count, sum of x, sum of x^2
    for (int a = 0; a < 3; ++a) {
        n[a] = double(hi[a]) - lo[a] + 1;
        const double mid = 0.5 * (double(hi[a]) + lo[a]) - ref[a];
        m1[a] = n[a] * mid;
        m2[a] = n[a] * (n[a] * n[a] - 1.0) / 12.0 + n[a] * mid * mid;
    }
    Moments m;
    m.s0 = n[0] * n[1] * n[2];
    for (int i = 0; i < 3; ++i) {
        m.s1[i] = m1[i] * m.s0 / n[i];
        for (int j = 0; j < 3; ++j)
            m.s2[i][j] = (i == j) ? m2[i] * m.s0 / n[i] : m1[i] * m1[j] * m.s0 / (n[i] * n[j]);
    }
    return m;
}

}  // namespace

MassProperties massProperties(const openvdb::FloatGrid& grid, double density, double epsilonVoxels, bool corrected)
{
    if (grid.getGridClass() != openvdb::GRID_LEVEL_SET)
        throw Error("grid '" + grid.getName() + "' is not a level set");
    if (!grid.hasUniformVoxels() || !grid.transform().isLinear())
        throw Error("grid '" + grid.getName() + "' needs a linear transform with cubic voxels");
    if (!(density > 0.0)) throw Error("density must be positive");
    const double g = grid.voxelSize()[0];
    const double eps = epsilonVoxels * g;
    if (corrected && grid.background() < eps + g)
        throw Error("grid '" + grid.getName() + "': narrow band too thin for the Heaviside (need eps + 1 voxel)");
    const auto& tree = grid.tree();
    const openvdb::CoordBBox bbox = grid.evalActiveVoxelBoundingBox();
    const openvdb::Coord ref = bbox.min() + openvdb::Coord(bbox.dim().x() / 2, bbox.dim().y() / 2, bbox.dim().z() / 2);

    // Voxel weight: H(-phi), by default minus the smoothing bias (heaviside.h, docs/method.md).
    const MassWeight weight(g, epsilonVoxels, corrected);

    // Leaf voxels (active and inactive): smoothed Heaviside weights, one accumulator per leaf.
    openvdb::tree::LeafManager<const openvdb::FloatTree> leaves(tree);
    std::vector<Moments> perLeaf(leaves.leafCount());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, leaves.leafCount()), [&](const auto& r) {
        for (size_t n = r.begin(); n != r.end(); ++n) {
            const auto& leaf = leaves.leaf(n);
            Moments m;
            for (auto it = leaf.cbeginValueAll(); it; ++it) {
                const double w = weight(double(*it));
                if (w == 0.0) continue;
                const openvdb::Coord c = it.getCoord();
                const double x[3] = {double(c[0] - ref[0]), double(c[1] - ref[1]), double(c[2] - ref[2])};
                m.addPoint(w, x);
            }
            perLeaf[n] = m;
        }
    });
    Moments total;
    for (const auto& m : perLeaf) total.add(m);  // fixed order: deterministic

    // Tiles above the leaf level: inside tiles (value <= -eps) weigh 1 per voxel, exactly.
    for (auto it = tree.cbeginValueAll(); it; ++it) {
        if (it.isVoxelValue()) continue;
        const double w = weight(double(*it));
        if (w == 0.0) continue;
        const openvdb::CoordBBox box = it.getBoundingBox();
        Moments m = boxMoments(box.min(), box.max(), ref);
        m.s0 *= w;
        for (int i = 0; i < 3; ++i) {
            m.s1[i] *= w;
            for (int j = 0; j < 3; ++j) m.s2[i][j] *= w;
        }
        total.add(m);
    }
    if (!(total.s0 > 0.0)) throw Error("grid '" + grid.getName() + "' encloses no volume");

    MassProperties mp;
    mp.density = density;
    const double g3 = g * g * g;
    mp.volume = total.s0 * g3;
    mp.mass = density * mp.volume;
    Eigen::Vector3d cIndex(total.s1[0] / total.s0, total.s1[1] / total.s0, total.s1[2] / total.s0);
    const openvdb::Vec3d cw = grid.indexToWorld(openvdb::Vec3d(ref[0] + cIndex[0], ref[1] + cIndex[1], ref[2] + cIndex[2]));
    mp.centroid = Eigen::Vector3d(cw[0], cw[1], cw[2]);
    // Second moment about the centroid, m^2 * m^3, plus each voxel's own cube term g^2/12.
    Eigen::Matrix3d C;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            C(i, j) = (total.s2[i][j] - total.s0 * cIndex[i] * cIndex[j]) * g * g * g3;
    C += Eigen::Matrix3d::Identity() * (mp.volume * g * g / 12.0);
    // The linear transform may rotate index axes into world axes.
    const openvdb::Mat3d R = grid.transform().baseMap()->getAffineMap()->getMat4().getMat3() * (1.0 / g);
    Eigen::Matrix3d Rw;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Rw(i, j) = R(j, i);  // OpenVDB matrices act on row vectors
    C = Rw * C * Rw.transpose();
    mp.inertia = density * (Eigen::Matrix3d::Identity() * C.trace() - C);
    diagonalise(mp);
    return mp;
}

}  // namespace lsgrain
