#include "dem_support.h"

#include <cmath>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>

namespace test {

openvdb::FloatGrid::Ptr sphereGrid(double R, double voxels)
{
    openvdb::initialize();
    return openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R), openvdb::Vec3f(0, 0, 0), float(R / voxels), 3.0f);
}

openvdb::FloatGrid::Ptr ellipsoidGrid(const Eigen::Vector3d& axes, const Eigen::Matrix3d& Q, const Eigen::Vector3d& ctr, double dx)
{
    openvdb::initialize();
    auto g = openvdb::FloatGrid::create(float(3 * dx));
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = g->getAccessor();
    const int n = int(std::ceil((axes.maxCoeff() + 4 * dx) / dx));
    const Eigen::Vector3i c0 = (ctr / dx).array().round().cast<int>();
    for (int i = c0.x() - n; i <= c0.x() + n; ++i)
        for (int j = c0.y() - n; j <= c0.y() + n; ++j)
            for (int k = c0.z() - n; k <= c0.z() + n; ++k) {
                const Eigen::Vector3d x = Eigen::Vector3d(i, j, k) * dx, y = Q.transpose() * (x - ctr);
                const double F = std::sqrt(y.cwiseQuotient(axes).squaredNorm());
                const Eigen::Vector3d gradF = y.cwiseQuotient(axes.cwiseProduct(axes)) / F;
                const double d = (F - 1) / gradF.norm();
                if (std::abs(d) < 3 * dx) acc.setValue(openvdb::Coord(i, j, k), float(d));
            }
    openvdb::tools::signedFloodFill(g->tree());
    return g;
}

openvdb::FloatGrid::Ptr boxGrid(double a, double b, double c, double dx)
{
    openvdb::initialize();
    const auto xf = openvdb::math::Transform::createLinearTransform(dx);
    return openvdb::tools::createLevelSetBox<openvdb::FloatGrid>(
        openvdb::math::BBox<openvdb::Vec3s>(openvdb::Vec3s(float(-a), float(-b), float(-c)), openvdb::Vec3s(float(a), float(b), float(c))),
        *xf, 3.0f);
}

std::shared_ptr<const lsgrain::Shape> shapeOf(const openvdb::FloatGrid& g, int nodes, unsigned seed)
{
    return std::make_shared<const lsgrain::Shape>(lsgrain::Shape::fromLevelSet(g, {2700, nodes, seed}));
}

}  // namespace test
