// APSS curvature (asperity/apss_curvature.h) against analytic curvatures.
#include "support.h"

#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/levelset/to_mesh.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <tbb/global_control.h>

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// k1 + k2 of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at its point nearest to p (p is on
/// the mesh, within a fraction of an edge of the surface): from the implicit function's gradient
/// g and Hessian H, (|g|^2 tr H - g.Hg) / |g|^3, evaluated at p scaled onto the ellipsoid.
double ellipsoidMeanSum(Eigen::Vector3d p, const Eigen::Vector3d& axes)
{
    const double s = std::sqrt((p.array() / axes.array()).square().sum());
    p /= s;
    const Eigen::Vector3d h = 2.0 / axes.array().square();
    const Eigen::Vector3d g = h.cwiseProduct(p);
    const double g2 = g.squaredNorm();
    return (g2 * h.sum() - g.dot(h.cwiseProduct(g))) / (g2 * std::sqrt(g2));
}

}  // namespace

TEST_CASE("APSS: a sphere of radius R has k1 + k2 = 2/R", "[asperity]")
{
    const double R = 0.04;
    const lsgrain::Mesh m = test::scaled(test::icosphere(5), Eigen::Vector3d::Constant(R));  // 10242 vertices
    const auto c = lsgrain::apssCurvatures(m);
    std::vector<double> err;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) err.push_back(c.value(v, lsgrain::CurvatureKind::Mean) * R / 2 - 1);
    const auto [lo, hi] = std::minmax_element(err.begin(), err.end());
    std::printf("APSS sphere: (k1+k2) R/2 - 1 median %+.2e, range %+.2e .. %+.2e; k1 k2 R^2 %.4f\n", median(err), *lo, *hi,
                c.value(0, lsgrain::CurvatureKind::Gauss) * R * R);
    CHECK(std::abs(median(err)) < 0.01);   // acceptance: 1 %
    CHECK(std::abs(*lo) < 0.02);           // and no vertex far off (the fit is exact for a sphere
    CHECK(std::abs(*hi) < 0.02);           //  up to the polyhedral sampling)
    CHECK(lsgrain::concaveFraction(c) == 0.0);
}

TEST_CASE("APSS: an ellipsoid (2, 1, 1) matches the analytic k1 + k2 field", "[asperity]")
{
    const Eigen::Vector3d axes(0.04, 0.02, 0.02);
    const lsgrain::Mesh m = test::scaled(test::icosphere(5), axes);
    const auto c = lsgrain::apssCurvatures(m);
    std::vector<double> err;
    for (std::size_t v = 0; v < m.vertices.size(); ++v)
        err.push_back(std::abs(c.value(v, lsgrain::CurvatureKind::Mean) / ellipsoidMeanSum(m.vertices[v], axes) - 1));
    std::printf("APSS ellipsoid (2,1,1): vertex-wise |relative error| of k1 + k2: median %.2e, 90th percentile %.2e\n",
                median(err), [&] { auto e = err; std::sort(e.begin(), e.end()); return e[e.size() * 9 / 10]; }());
    CHECK(median(err) < 0.02);  // acceptance: 2 %
}

TEST_CASE("APSS: the neck of two merged spheres is concave", "[asperity]")
{
    openvdb::initialize();
    const float R = 0.02f, dx = 0.0008f;
    auto a = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(R, openvdb::Vec3f(-0.015f, 0, 0), dx, 3.0f);
    auto b = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(R, openvdb::Vec3f(0.015f, 0, 0), dx, 3.0f);
    openvdb::tools::csgUnion(*a, *b);
    const lsgrain::Mesh m = lsgrain::levelSetToMesh(*a);
    const auto c = lsgrain::apssCurvatures(m);
    std::vector<double> neck, cap;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
        const double x = m.vertices[v].x(), h = c.value(v, lsgrain::CurvatureKind::Mean);
        if (!std::isfinite(h)) continue;
        if (std::abs(x) < 0.001) neck.push_back(h);
        if (x > 0.03) cap.push_back(h);
    }
    std::printf("APSS two spheres: median k1 + k2 at the neck %.1f 1/m, at the far cap %.1f 1/m (2/R = %.1f)\n",
                median(neck), median(cap), 2 / R);
    REQUIRE(neck.size() > 20);
    CHECK(median(neck) < 0);                                   // concave
    CHECK(median(cap) == Approx(2 / R).epsilon(0.05));          // convex cap as a sphere
    CHECK(lsgrain::concaveFraction(c) > 0.0);
}

TEST_CASE("APSS: bad options are refused", "[asperity]")
{
    lsgrain::ApssOptions o;
    o.filterScale = 0.5;
    CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("filter scale"));
    CHECK_THROWS_WITH(lsgrain::curvatureKind("median"), Catch::Contains("unknown curvature"));
}

TEST_CASE("APSS: the same curvatures for 1 and 2 threads", "[asperity]")
{
    const lsgrain::Mesh m = test::scaled(test::icosphere(4), Eigen::Vector3d(0.04, 0.025, 0.02));
    auto run = [&](int threads) {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
        return lsgrain::apssCurvatures(m);
    };
    const auto a = run(1), b = run(2);
    CHECK(a.k1 == b.k1);  // bit-identical: every vertex is computed alone, sums in a fixed order
    CHECK(a.k2 == b.k2);
}
