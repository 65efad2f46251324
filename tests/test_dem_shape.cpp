// LS-DEM Shape (dem/shape.h): principal frame, mass properties, surface nodes, trilinear sampling.
#include "dem_support.h"
#include "lsgrain/dem/shape.h"

#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <openvdb/tools/LevelSetSphere.h>

namespace {

constexpr double kRho = 2700;

}  // namespace

TEST_CASE("Shape of a sphere: mass, inertia, nodes, bounding radius, sampling", "[dem]")
{
    openvdb::initialize();
    const double R = 0.02, dx = R / 25;
    const Eigen::Vector3d ctr(0.0013, -0.0007, 0.0021);
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R), openvdb::Vec3f(ctr.x(), ctr.y(), ctr.z()), float(dx), 3.0f);
    const lsgrain::Shape s = lsgrain::Shape::fromLevelSet(*g, {kRho, 2000, 1});
    const double m = kRho * 4.0 / 3.0 * M_PI * R * R * R, I = 0.4 * m * R * R;
    double area = 0, area2 = 0, rmin = 1e9, rmax = 0, amin = 1e9, amax = 0;
    for (const auto& n : s.nodes()) {
        area += n.area;
        area2 += n.area * n.area;
        rmin = std::min(rmin, n.x.norm()), rmax = std::max(rmax, n.x.norm());
        amin = std::min(amin, n.area), amax = std::max(amax, n.area);
    }
    std::printf("Shape sphere: %zu nodes, mass %+.2e, inertia %+.2e/%+.2e/%+.2e, area %+.2e (relative), node radius %.4f..%.4f R, "
                "node area %.2f..%.2f of mean, centre off by %.2e dx, bounding radius %.3f R\n",
                s.nodes().size(), s.mass() / m - 1, s.principalInertia()[0] / I - 1, s.principalInertia()[1] / I - 1,
                s.principalInertia()[2] / I - 1, area / (4 * M_PI * R * R) - 1, rmin / R, rmax / R,
                amin * s.nodes().size() / area, amax * s.nodes().size() / area, (s.centre() - ctr).norm() / dx,
                s.boundingRadius() / R);
    CHECK(s.mass() == Approx(m).epsilon(1e-3));  // Appendix mass at R/dx = 25: ~1e-5 (docs/validation.md)
    for (int a = 0; a < 3; ++a) CHECK(s.principalInertia()[a] == Approx(I).epsilon(1e-2));
    CHECK((s.centre() - ctr).norm() < 0.01 * dx);
    CHECK(std::abs(int(s.nodes().size()) - 2000) <= 40);        // within 2 % of the request
    CHECK(area == Approx(4 * M_PI * R * R).epsilon(0.01));       // iso-surface mesh area (faceting < 1 %)
    CHECK(rmin > R - 0.1 * dx);                                  // nodes on the zero level set
    CHECK(rmax < R + 0.1 * dx);
    const double meanA = area / s.nodes().size(), cv = std::sqrt(area2 / s.nodes().size() - meanA * meanA) / meanA;
    std::printf("Shape sphere: node area coefficient of variation %.3f\n", cv);
    // Poisson-disk Voronoi cells (dart throwing) vary by ~15-20 % (0.17 measured with the
    // restricted-Voronoi areas); uniformly random nodes would give ~0.5 (Poisson-Voronoi cells).
    CHECK(cv < 0.25);
    CHECK(s.boundingRadius() >= rmax);
    // Trilinear sampling through an accessor: phi = |y| - R and the gradient is radial.
    auto acc = s.grid().getConstUnsafeAccessor();
    double worstPhi = 0, worstDir = 0;
    for (int k = 0; k < 500; ++k) {
        const Eigen::Vector3d dir = Eigen::Vector3d(std::sin(k * 0.7) * std::cos(k * 1.3), std::sin(k * 0.7) * std::sin(k * 1.3),
                                                    std::cos(k * 0.7)).normalized();
        const double r = R + dx * (-2.0 + 4.0 * (k % 17) / 16.0);
        double phi;
        Eigen::Vector3d grad;
        REQUIRE(lsgrain::sampleShape(s, acc, r * dir, phi, grad));
        worstPhi = std::max(worstPhi, std::abs(phi - (r - R)) / dx);
        worstDir = std::max(worstDir, 1.0 - grad.normalized().dot(dir));
    }
    std::printf("Shape sphere sampling within 2 voxels of the surface: |phi - (r - R)| <= %.3f voxel, 1 - cos(gradient, radial) <= %.1e\n",
                worstPhi, worstDir);
    CHECK(worstPhi < 0.05);   // trilinear interpolation of a distance field: O(dx^2 / R) error
    CHECK(worstDir < 1e-3);
    double phi;
    Eigen::Vector3d grad;
    CHECK_FALSE(lsgrain::sampleShape(s, acc, Eigen::Vector3d(2 * R, 0, 0), phi, grad));  // beyond the band
}

TEST_CASE("Shape of a rotated ellipsoid: principal frame along its axes", "[dem]")
{
    const Eigen::Vector3d axes(0.03, 0.02, 0.01);
    const Eigen::Matrix3d Q = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Vector3d ctr(0.004, -0.002, 0.001);
    auto g = test::ellipsoidGrid(axes, Q, ctr, 0.0006);
    const lsgrain::Shape s = lsgrain::Shape::fromLevelSet(*g, {kRho, 1500, 7});
    const double m = kRho * 4.0 / 3.0 * M_PI * axes.prod();
    const Eigen::Vector3d I(m / 5 * (axes[1] * axes[1] + axes[2] * axes[2]), m / 5 * (axes[0] * axes[0] + axes[2] * axes[2]),
                            m / 5 * (axes[0] * axes[0] + axes[1] * axes[1]));  // ascending: about the long axis first
    std::printf("Shape ellipsoid: mass %+.2e, inertia %+.2e/%+.2e/%+.2e, |cos| of body x, y, z with the axes %.5f %.5f %.5f\n",
                s.mass() / m - 1, s.principalInertia()[0] / I[0] - 1, s.principalInertia()[1] / I[1] - 1,
                s.principalInertia()[2] / I[2] - 1, std::abs(s.rotation().col(0).dot(Q.col(0))),
                std::abs(s.rotation().col(1).dot(Q.col(1))), std::abs(s.rotation().col(2).dot(Q.col(2))));
    CHECK(s.mass() == Approx(m).epsilon(5e-3));
    for (int a = 0; a < 3; ++a) CHECK(s.principalInertia()[a] == Approx(I[a]).epsilon(0.01));
    for (int a = 0; a < 3; ++a) CHECK(std::abs(s.rotation().col(a).dot(Q.col(a))) > 0.999);
    CHECK(s.rotation().determinant() == Approx(1.0));
    // In the body frame the tips of the axes lie on the surface.
    auto acc = s.grid().getConstUnsafeAccessor();
    for (int a = 0; a < 3; ++a) {
        double phi;
        Eigen::Vector3d grad;
        REQUIRE(lsgrain::sampleShape(s, acc, Eigen::Vector3d::Unit(a) * axes[a], phi, grad));
        CHECK(std::abs(phi) < 0.1 * 0.0006);
        CHECK(std::abs(grad.normalized()[a]) > 0.99);  // normal along the body axis there
    }
    double rmax = 0;
    for (const auto& n : s.nodes()) rmax = std::max(rmax, n.x.norm());
    std::printf("Shape ellipsoid: farthest node %.4f a, bounding radius %.4f a\n", rmax / axes[0], s.boundingRadius() / axes[0]);
    CHECK(rmax <= axes[0] * 1.001);                              // no node beyond the tip
    CHECK(s.boundingRadius() <= axes[0] + 0.0006 * 1.001);       // tip + one voxel
}

TEST_CASE("Shape nodes are deterministic for a seed, bad options are refused", "[dem]")
{
    openvdb::initialize();
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.01f, openvdb::Vec3f(0.0f), 0.0005f, 3.0f);
    const auto a = lsgrain::Shape::fromLevelSet(*g, {kRho, 300, 3}), b = lsgrain::Shape::fromLevelSet(*g, {kRho, 300, 3});
    REQUIRE(a.nodes().size() == b.nodes().size());
    for (std::size_t k = 0; k < a.nodes().size(); ++k) CHECK(a.nodes()[k].x == b.nodes()[k].x);
    lsgrain::ShapeOptions o;
    o.nodes = 3;
    CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("node count"));
}

TEST_CASE("Shape sampling through its block table equals the accessor's trilinear, in the band, in tiles and off the box", "[dem]")
{
    openvdb::initialize();
    const double R = 0.02, dx = R / 25;  // interior tiles: the solid core holds whole 8^3 blocks without leaves
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R), openvdb::Vec3f(0.0004f, 0, -0.0002f), float(dx), 3.0f);
    const lsgrain::Shape s = lsgrain::Shape::fromLevelSet(*g, {kRho, 200, 1});
    auto acc = s.grid().getConstUnsafeAccessor();
    const openvdb::FloatGrid::ConstAccessor ref = s.grid().getConstAccessor();
    int inBand = 0, inTile = 0, outside = 0, mismatch = 0;
    std::uint64_t state = 12345;
    auto U = [&state] { state = state * 6364136223846793005ull + 1442695040888963407ull; return double(state >> 11) * 0x1.0p-53; };
    for (int k = 0; k < 20000; ++k) {
        // index-space points over 1.6 R around the sphere: band, interior tiles and beyond the leaves' box
        const Eigen::Vector3d ijk = s.indexOffset() + (1.6 * R / dx) * Eigen::Vector3d(2 * U() - 1, 2 * U() - 1, 2 * U() - 1);
        double phi;
        Eigen::Vector3d gi;
        const bool active = lsgrain::sampleIndex(s, acc, ijk, phi, gi);
        // The independent computation: the 8 corners read one by one through OpenVDB's accessor.
        const openvdb::Coord c0(int(std::floor(ijk.x())), int(std::floor(ijk.y())), int(std::floor(ijk.z())));
        double v[2][2][2];
        bool on = false;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                for (int l = 0; l < 2; ++l) {
                    const openvdb::Coord c = c0.offsetBy(i, j, l);
                    v[i][j][l] = ref.getValue(c);
                    on |= ref.isValueOn(c);
                }
        const double fx = ijk.x() - c0.x(), fy = ijk.y() - c0.y(), fz = ijk.z() - c0.z();
        double expect = 0;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                for (int l = 0; l < 2; ++l) expect += v[i][j][l] * (i ? fx : 1 - fx) * (j ? fy : 1 - fy) * (l ? fz : 1 - fz);
        if (!on) expect = v[0][0][0];  // off the band the sample is the corner's background value
        (on ? inBand : expect < 0 ? inTile : outside) += 1;
        // 1e-12 voxel (8e-16 m): the two orders of summation differ by rounding only, ~1e-18 m on
        // values of at most the band width (2.4e-3 m)
        if (active != on || std::abs(phi - expect) > 1e-12 * dx) ++mismatch;
    }
    std::printf("Shape block sampling: %d samples in the band, %d in interior tiles, %d outside, %d differ from the accessor\n",
                inBand, inTile, outside, mismatch);
    CHECK(mismatch == 0);
    CHECK(inBand > 500);   // each kind of region was sampled (the band is ~7 % of the cube's volume)
    CHECK(inTile > 500);
    CHECK(outside > 500);
}
