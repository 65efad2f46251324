// Level-set mass properties (Appendix A.1-A.4) against analytic spheres and a dense recount.
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/heaviside.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <openvdb/tools/LevelSetSphere.h>
#include <tbb/global_control.h>

namespace {

openvdb::FloatGrid::Ptr sphere(double R, int N, const openvdb::Vec3f& centre)
{
    openvdb::initialize();
    return openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R), centre, float(2 * R / N), 5.0f);
}

const openvdb::Vec3f kCentre(0.0011f, -0.0007f, 0.0003f);  // off-lattice: no special symmetry

}  // namespace

TEST_CASE("heaviside has the A.1 shape with the 1/pi term", "[levelset]")
{
    const double eps = 1.5;
    CHECK(lsgrain::heaviside(0.0, eps) == Approx(0.5));
    CHECK(lsgrain::heaviside(-eps, eps) == 0.0);
    CHECK(lsgrain::heaviside(eps, eps) == 1.0);
    for (double x : {0.1, 0.7, 1.3}) CHECK(lsgrain::heaviside(x, eps) + lsgrain::heaviside(-x, eps) == Approx(1.0));
    // With the 1/pi, H' = (1 + cos(pi x/eps))/(2 eps) vanishes at +-eps: H is C1 there.
    const double h = 1e-6;
    CHECK((lsgrain::heaviside(eps - h, eps) - lsgrain::heaviside(eps - 2 * h, eps)) / h == Approx(0.0).margin(1e-5));
    CHECK((lsgrain::heaviside(h, eps) - lsgrain::heaviside(-h, eps)) / (2 * h) == Approx(1.0 / eps).epsilon(1e-6));
}

TEST_CASE("sinPi and the tabulated mass weight agree with their definitions", "[levelset]")
{
    double sinErr = 0, tabErr = 0;
    const lsgrain::MassWeight exact(1.0, 1.5, true);
    const lsgrain::MassWeightTable table(1.5, true);
    for (int k = -100000; k <= 100000; ++k) {
        const double r = k / 100000.0;  // sinPi on [-1, 1]
        sinErr = std::max(sinErr, std::abs(lsgrain::sinPi(r) - std::sin(M_PI * r)));
        const double u = 3.0 * r + 1e-7 * (k % 7);  // weight on [-3, 3] voxels, off the table nodes
        tabErr = std::max(tabErr, std::abs(table(u) - exact(u)));
    }
    std::printf("sinPi max error %.2e; tabulated mass weight max error %.2e per voxel\n", sinErr, tabErr);
    CHECK(sinErr < 1e-11);  // degree-15 Taylor polynomial on |pi r| <= pi/2
    CHECK(tabErr < 1e-6);   // linear interpolation, h = 1/512: h^2/8 max|w''| ~ 5e-7
}

TEST_CASE("sphere at N = 50: volume, centroid and inertia match the analytic sphere", "[levelset]")
{
    const double R = 0.03, rho = 2700;
    const auto grid = sphere(R, 50, kCentre);
    const auto mp = lsgrain::massProperties(*grid, rho);
    const double V = 4.0 / 3.0 * M_PI * R * R * R;
    // Acceptance: 0.5 %. The smoothed Heaviside's error is O(dx^2); we see ~0.05 %.
    CHECK(mp.volume == Approx(V).epsilon(0.005));
    CHECK(mp.mass == Approx(rho * V).epsilon(0.005));
    CHECK((mp.centroid - Eigen::Vector3d(kCentre[0], kCentre[1], kCentre[2])).norm() < 0.01 * grid->voxelSize()[0]);
    const double I = 0.4 * rho * V * R * R;
    for (int i = 0; i < 3; ++i) CHECK(mp.principalMoments[i] == Approx(I).epsilon(0.005));
    // Off-diagonal terms vanish for a sphere (relative to I): only lattice noise.
    CHECK(std::abs(mp.inertia(0, 1)) < 1e-4 * I);
    CHECK(std::abs(mp.inertia(0, 2)) < 1e-4 * I);
}

TEST_CASE("A.2 as printed over-counts a sphere by the predicted smoothing bias", "[levelset]")
{
    // Excess volume of H(-phi) on a sphere: 6 (1/6 - 1/pi^2) eps^2 / R^2 (relative), eps = 1.5 dx.
    const double R = 0.03, V = 4.0 / 3.0 * M_PI * R * R * R;
    const auto grid = sphere(R, 50, kCentre);
    const double eps = 1.5 * grid->voxelSize()[0];
    const double predicted = 6.0 * (1.0 / 6.0 - 1.0 / (M_PI * M_PI)) * eps * eps / (R * R);
    const double paper = lsgrain::massProperties(*grid, 1.0, 1.5, false).volume / V - 1.0;
    const double fixed = lsgrain::massProperties(*grid, 1.0, 1.5, true).volume / V - 1.0;
    std::printf("sphere N=50 volume error: A.2 %.3e (predicted bias %.3e), corrected %.3e\n", paper, predicted, fixed);
    // The bias dominates the printed estimator: it explains all but 5 % of its error...
    CHECK(paper == Approx(predicted).epsilon(0.05));
    // ... and the corrected estimator is at least 10x closer.
    CHECK(std::abs(fixed) < 0.1 * std::abs(paper));
}

TEST_CASE("sphere volume error shrinks with resolution (N = 25, 50, 100)", "[levelset]")
{
    const double R = 0.03, V = 4.0 / 3.0 * M_PI * R * R * R;
    const int Ns[3] = {25, 50, 100};
    for (bool corrected : {false, true}) {
        double err[3];
        for (int k = 0; k < 3; ++k)
            err[k] = std::abs(lsgrain::massProperties(*sphere(R, Ns[k], kCentre), 1.0, 1.5, corrected).volume / V - 1.0);
        std::printf("sphere volume error (%s): N=25 %.3e, N=50 %.3e, N=100 %.3e; observed order %.2f, %.2f\n",
                    corrected ? "corrected" : "A.2 as printed", err[0], err[1], err[2], std::log2(err[0] / err[1]),
                    std::log2(err[1] / err[2]));
        CHECK(err[1] < err[0]);
        CHECK(err[2] < err[1]);
        // At least second order: the midpoint rule with a smooth Heaviside (the correction removes
        // the eps^2 term and leaves higher-order and lattice terms).
        CHECK(std::log2(err[0] / err[2]) / 2.0 > 1.9);
    }
}

TEST_CASE("interior tiles are counted exactly: sparse sum equals a dense recount", "[levelset]")
{
    const auto grid = sphere(0.03, 50, kCentre);
    // The sparse grid must hold interior tiles for this test to mean anything.
    openvdb::Index64 tiles = 0;
    for (auto it = grid->tree().cbeginValueAll(); it; ++it)
        if (!it.isVoxelValue() && *it < 0) ++tiles;
    REQUIRE(tiles > 0);
    // Independent dense recount over the whole bounding box, through an accessor.
    const double g = grid->voxelSize()[0], eps = 1.5 * g;
    openvdb::CoordBBox bbox = grid->evalActiveVoxelBoundingBox();
    auto acc = grid->getConstAccessor();
    double s0 = 0, sx = 0, sxx = 0;
    for (auto c = bbox.begin(); c; ++c) {
        const double phi = acc.getValue(*c);
        const double x = -phi;
        const double w = x <= -eps ? 0.0 : x >= eps ? 1.0 : 0.5 * (1 + x / eps + std::sin(M_PI * x / eps) / M_PI);
        const double px = (*c)[0] * g;
        s0 += w;
        sx += w * px;
        sxx += w * px * px;
    }
    const auto mp = lsgrain::massProperties(*grid, 1.0, 1.5, /*corrected=*/false);  // A.2-A.4 as printed
    // Only summation order differs: agreement to rounding.
    CHECK(mp.volume == Approx(s0 * g * g * g).epsilon(1e-10));
    CHECK(mp.centroid.x() == Approx(sx / s0).epsilon(1e-9));
    // Second moment about the centroid along x, plus the cube term g^2/12 per voxel.
    const double cxx = (sxx / s0 - (sx / s0) * (sx / s0) + g * g / 12.0) * s0 * g * g * g;
    const double Iyy_plus_Izz_minus_Ixx = mp.inertia(1, 1) + mp.inertia(2, 2) - mp.inertia(0, 0);  // = 2 Cxx
    CHECK(Iyy_plus_Izz_minus_Ixx / 2.0 == Approx(cxx).epsilon(1e-8));
}

TEST_CASE("mass properties are bit-identical for 1 and 2 threads", "[levelset]")
{
    const auto grid = sphere(0.03, 50, kCentre);
    lsgrain::MassProperties a, b;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        a = lsgrain::massProperties(*grid, 2700);
    }
    {
        tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
        b = lsgrain::massProperties(*grid, 2700);
    }
    CHECK(a.volume == b.volume);
    CHECK(a.centroid == b.centroid);
    CHECK(a.inertia == b.inertia);
}
