// Tests of generateBallast / sampleGradingDiameter (lsgrain/generate/ballast_generator.h).
#include "lsgrain/generate/ballast_generator.h"
#include "lsgrain/mesh/clean_mesh.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <map>

using namespace lsgrain;

namespace {

double deqOf(const Mesh& m) { return std::cbrt(6.0 * signedVolume(m) / M_PI); }

/// Uses of each undirected edge, and of each directed edge.
void edgeCounts(const Mesh& m, std::map<std::pair<int, int>, int>& undirected,
                std::map<std::pair<int, int>, int>& directed)
{
    for (const auto& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            const int a = t[e], b = t[(e + 1) % 3];
            ++undirected[std::minmax(a, b)];
            ++directed[{a, b}];
        }
}

Eigen::Vector3d centroidOf(const Mesh& m)
{
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    double v6 = 0;
    for (const auto& t : m.triangles) {
        const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        const double d = a.dot(b.cross(c));
        v6 += d;
        s += d * (a + b + c);
    }
    return s / (4.0 * v6);
}

}  // namespace

TEST_CASE("generated particles are closed solids of the drawn size", "[generator]")
{
    BallastOptions o;
    const auto set = generateBallast(o);
    REQUIRE(set.size() == 12);
    for (const auto& p : set) {
        std::map<std::pair<int, int>, int> und, dir;
        edgeCounts(p.mesh, und, dir);
        for (const auto& [e, n] : und) REQUIRE(n == 2);  // closed, manifold
        for (const auto& [e, n] : dir) REQUIRE(n == 1);  // consistently wound
        REQUIRE(signedVolume(p.mesh) > 0);               // outward
        // Scaling is the last step: only rounding separates the two (1e-9 is generous).
        CHECK(deqOf(p.mesh) == Approx(p.deq).epsilon(1e-9));
        CHECK(p.deq >= o.dMin);
        CHECK(p.deq <= o.dMax);
        // Centroid moved to the origin exactly; rounding only (1e-9 D).
        CHECK(centroidOf(p.mesh).norm() < 1e-9 * p.deq);
        // Moderate size at the defaults (aim 1,000-4,000 triangles; loose bounds).
        CHECK(p.mesh.triangles.size() >= 500);
        CHECK(p.mesh.triangles.size() <= 6000);
    }
}

TEST_CASE("generated particles pass cleanMesh untouched", "[generator]")
{
    for (const auto& p : generateBallast(BallastOptions{})) {
        MeshReport r;
        const Mesh clean = cleanMesh(p.mesh, "generated", CleanOptions{}, r);
        CHECK(r.weldedVertices == p.mesh.vertices.size());  // no duplicated positions
        CHECK(r.degenerateDropped == 0);
        CHECK(r.zeroAreaKept == 0);
        CHECK(r.boundaryEdges == 0);
        CHECK(r.nonManifoldEdges == 0);
        CHECK(r.reorientedTriangles == 0);
        CHECK(!r.insideOutFlipped);
        CHECK(r.shells == 1);
        CHECK(clean.triangles.size() == p.mesh.triangles.size());
    }
}

TEST_CASE("without roughness the particles are exactly convex", "[generator]")
{
    BallastOptions o;
    o.count = 40;
    o.roughness = 0;
    o.seed = 7;
    for (const auto& p : generateBallast(o)) {
        const auto& v = p.mesh.vertices;
        double worst = -1;
        for (const auto& t : p.mesh.triangles) {
            const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
            for (const auto& x : v) worst = std::max(worst, n.dot(x - v[t[0]]));
        }
        // Every vertex on the inner side of every face plane; the tolerance covers rounding of
        // the plane intersections and of the triangle normals.
        CHECK(worst <= 1e-9 * p.deq);
    }
}

TEST_CASE("roughness moves the surface by about its amplitude, without folds", "[generator]")
{
    BallastOptions o;
    const double amp = o.roughness;
    const auto rough = generateBallast(o);
    o.roughness = 0;
    const auto smooth = generateBallast(o);  // same random draws, same topology
    for (std::size_t i = 0; i < rough.size(); ++i) {
        const Mesh &r = rough[i].mesh, &s = smooth[i].mesh;
        REQUIRE(r.triangles == s.triangles);
        double moved = 0;
        for (std::size_t k = 0; k < r.vertices.size(); ++k)
            moved = std::max(moved, (r.vertices[k] - s.vertices[k]).norm());
        // The field is <= roughness D; re-centring and re-scaling add at most about as much
        // again each, hence 3x. A field with 6-10 bumps of random sign peaks well above 0.2x.
        CHECK(moved > 0.2 * amp * rough[i].deq);
        CHECK(moved < 3.0 * amp * rough[i].deq);
        // Star-shaped about the centroid (origin): every triangle faces away from it (no folds).
        for (const auto& t : r.triangles) {
            const auto &a = r.vertices[t[0]], &b = r.vertices[t[1]], &c = r.vertices[t[2]];
            REQUIRE((b - a).cross(c - a).dot(-a) < 0);
        }
    }
}

TEST_CASE("generation is deterministic in the seed", "[generator]")
{
    BallastOptions o;
    o.count = 4;
    const auto a = generateBallast(o), b = generateBallast(o);
    o.seed = 2;
    const auto c = generateBallast(o);
    for (int i = 0; i < 4; ++i) {
        CHECK(a[i].deq == b[i].deq);  // bit-identical
        CHECK(a[i].mesh.vertices == b[i].mesh.vertices);
        CHECK(a[i].mesh.triangles == b[i].mesh.triangles);
        CHECK(a[i].mesh.vertices != c[i].mesh.vertices);
        CHECK(a[i].deq != c[i].deq);
    }
    // Particle i does not depend on how many are generated.
    o.seed = 1;
    o.count = 2;
    const auto d = generateBallast(o);
    CHECK(d[1].mesh.vertices == a[1].mesh.vertices);
}

TEST_CASE("grading inverse CDF", "[generator]")
{
    const double dMin = 0.0224, dMax = 0.063;
    CHECK(sampleGradingDiameter(0.0, dMin, dMax) == dMin);  // exact by construction
    CHECK(sampleGradingDiameter(std::nextafter(1.0, 0.0), dMin, dMax) == Approx(dMax).epsilon(1e-12));
    // Knots of the table: passing 10 % at 31.5 mm, 40 % at 40 mm, 75 % at 50 mm (rounding only).
    CHECK(sampleGradingDiameter(0.10, dMin, dMax) == Approx(0.0315).epsilon(1e-12));
    CHECK(sampleGradingDiameter(0.40, dMin, dMax) == Approx(0.040).epsilon(1e-12));
    CHECK(sampleGradingDiameter(0.75, dMin, dMax) == Approx(0.050).epsilon(1e-12));
    // Log-linear between knots: half way from 40 % to 75 % is the geometric mean of 40 and 50 mm.
    CHECK(sampleGradingDiameter(0.575, dMin, dMax) == Approx(std::sqrt(0.040 * 0.050)).epsilon(1e-12));
    double prev = 0;
    for (int i = 0; i < 1000; ++i) {
        const double d = sampleGradingDiameter(i / 1000.0, dMin, dMax);
        CHECK(d > prev);  // strictly increasing
        prev = d;
    }
    // Another range: knots mapped onto it, ends kept.
    CHECK(sampleGradingDiameter(0.0, 0.01, 0.02) == 0.01);
    CHECK(sampleGradingDiameter(std::nextafter(1.0, 0.0), 0.01, 0.02) == Approx(0.02).epsilon(1e-12));
    CHECK(sampleGradingDiameter(0.5, 0.03, 0.03) == Approx(0.03).epsilon(1e-15));
    CHECK_THROWS_AS(sampleGradingDiameter(0.5, 0.03, 0.02), Error);
}

TEST_CASE("invalid generator options are refused", "[generator]")
{
    BallastOptions o;
    o.dMin = 0;
    CHECK_THROWS_AS(generateBallast(o), Error);
    o = BallastOptions{};
    o.subdivisions = 7;
    CHECK_THROWS_AS(generateBallast(o), Error);
    o = BallastOptions{};
    o.roughness = -0.01;
    CHECK_THROWS_AS(generateBallast(o), Error);
    o = BallastOptions{};
    o.count = 0;
    CHECK(generateBallast(o).empty());
}
