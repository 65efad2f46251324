// Shape indices through the whole mesh -> level set -> measure pipeline, at N = 50.
#include "support.h"

#include "lsgrain/shape/measure.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

namespace {

lsgrain::ShapeRecord measure(const lsgrain::Mesh& m)
{
    lsgrain::ParticleOptions o;  // N = 50, 2700 kg/m^3
    return lsgrain::measureLoadedMesh(test::asLoaded(m), o);
}

/// Mean over a cube face of the angle between the face normal and the centre-to-point vector:
/// (1/4) int_{[-1,1]^2} arccos(1/sqrt(1+u^2+v^2)) du dv, by a fine midpoint rule.
double cubeAlphaDeg()
{
    const int n = 2000;
    double s = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double u = -1 + (i + 0.5) * 2.0 / n, v = -1 + (j + 0.5) * 2.0 / n;
            s += std::acos(1.0 / std::sqrt(1 + u * u + v * v));
        }
    return s / (double(n) * n) * 180.0 / M_PI;
}

}  // namespace

TEST_CASE("sphere: alpha_p ~ 0, F = E = 1, sphericity 1", "[shape]")
{
    const auto m = test::scaled(test::icosphere(5), {0.03, 0.03, 0.03});
    const auto r = measure(m);
    std::printf("sphere N=50: alpha_p %.3f deg, F %.4f, E %.4f, sphericity %.4f\n", r.indices.alphaPDeg,
                r.indices.flakiness, r.indices.elongation, r.indices.sphericity);
    CHECK(r.indices.alphaPDeg < 0.5);  // acceptance: < 0.5 degrees
    // Lattice anisotropy of the voxelised sphere moves the axes by well under 0.5 %.
    CHECK(r.indices.flakiness == Approx(1.0).epsilon(0.005));
    CHECK(r.indices.elongation == Approx(1.0).epsilon(0.005));
    CHECK(r.indices.zingg == "equant");
    // Iso-surface area of a smooth sphere at N = 50 is within ~1 %.
    CHECK(r.indices.sphericity == Approx(1.0).epsilon(0.01));
    CHECK(r.mass.volume == Approx(test::polyhedral(m, 1).volume).epsilon(0.005));
}

TEST_CASE("ellipsoid (2, 1, 0.5): F and E within 1 %", "[shape]")
{
    const auto m = test::scaled(test::icosphere(5), {0.04, 0.02, 0.01});
    const auto r = measure(m);
    std::printf("ellipsoid (2,1,0.5) N=50: F %.4f, E %.4f, L %.5f m, I %.5f m, S %.5f m\n", r.indices.flakiness,
                r.indices.elongation, r.indices.L, r.indices.I, r.indices.S);
    CHECK(r.indices.flakiness == Approx(0.5).epsilon(0.01));
    CHECK(r.indices.elongation == Approx(0.5).epsilon(0.01));
    CHECK(r.indices.zingg == "bladed");
    // Inertia-equivalent ellipsoid recovers the axes themselves (full lengths 8, 4, 2 cm) within 1 %.
    CHECK(r.indices.L == Approx(0.08).epsilon(0.01));
    CHECK(r.indices.S == Approx(0.02).epsilon(0.01));
}

TEST_CASE("cube: alpha_p matches the analytic face mean within 1 degree", "[shape]")
{
    const double exact = cubeAlphaDeg();
    CHECK(exact == Approx(36.05).margin(0.01));  // 36.05 deg, from the integral above
    const auto r = measure(test::box(0.02, 0.02, 0.02, 4));
    std::printf("cube N=50: alpha_p %.3f deg (analytic %.3f), volume error %+.3f %%, sphericity %.4f\n",
                r.indices.alphaPDeg, exact, 100 * (r.mass.volume / 6.4e-5 - 1), r.indices.sphericity);
    CHECK(r.indices.alphaPDeg == Approx(exact).margin(1.0));
    CHECK(r.indices.flakiness == Approx(1.0).epsilon(0.005));
    CHECK(r.indices.elongation == Approx(1.0).epsilon(0.005));
    // Cube volume: level set rounds edges and corners by ~a voxel; 0.5 % at N = 50.
    CHECK(r.mass.volume == Approx(0.04 * 0.04 * 0.04).epsilon(0.005));
}

TEST_CASE("a rotated and translated copy gives the same indices", "[shape]")
{
    const auto m = test::scaled(test::box(0.03, 0.02, 0.012, 4), {1, 1, 1});
    auto moved = m;
    lsgrain::transform(moved, test::rotation(7), Eigen::Vector3d(0.31, -0.12, 0.05));
    const auto a = measure(m), b = measure(moved);
    // Different voxelisation of the same body: differences are lattice noise (well under these).
    CHECK(b.mass.volume == Approx(a.mass.volume).epsilon(0.002));
    CHECK(b.indices.flakiness == Approx(a.indices.flakiness).margin(0.005));
    CHECK(b.indices.elongation == Approx(a.indices.elongation).margin(0.005));
    CHECK(b.indices.alphaPDeg == Approx(a.indices.alphaPDeg).margin(0.5));
    CHECK(b.indices.sphericity == Approx(a.indices.sphericity).margin(0.005));
    const Eigen::Vector3d expected = test::rotation(7) * a.mass.centroid + Eigen::Vector3d(0.31, -0.12, 0.05);
    CHECK((b.mass.centroid - expected).norm() < 0.05 * a.voxelSize);
}

TEST_CASE("Zingg classes follow the 2/3 limits", "[shape]")
{
    CHECK(lsgrain::zinggClass(0.9, 0.9) == "equant");
    CHECK(lsgrain::zinggClass(0.5, 0.9) == "oblate");
    CHECK(lsgrain::zinggClass(0.9, 0.5) == "prolate");
    CHECK(lsgrain::zinggClass(0.5, 0.5) == "bladed");
}

TEST_CASE("an internal void stays empty in the level set", "[shape]")
{
    lsgrain::Mesh outer = test::scaled(test::icosphere(4), {0.03, 0.03, 0.03});
    lsgrain::Mesh hole = test::scaled(test::icosphere(4), {0.015, 0.015, 0.015});
    lsgrain::flipWinding(hole);
    const int base = int(outer.vertices.size());
    for (const auto& v : hole.vertices) outer.vertices.push_back(v);
    for (auto t : hole.triangles) outer.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    lsgrain::MeshReport rep;
    const lsgrain::Mesh clean = lsgrain::cleanMesh(outer, "void", {}, rep);
    REQUIRE(rep.voidShells == 1);
    const auto r = measure(clean);
    // Exact: polyhedral outer minus inner; level-set error at N = 50 is ~1e-4 (0.5 % allowed).
    const double exact = test::polyhedral(clean, 1).volume;
    CHECK(r.mass.volume == Approx(exact).epsilon(0.005));
    CHECK(exact < 0.9 * test::polyhedral(test::scaled(test::icosphere(4), {0.03, 0.03, 0.03}), 1).volume);
}
