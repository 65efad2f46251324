// cleanMesh: welding, orientation, voids, stray shells and refusals.
#include "support.h"

#include "lsgrain/mesh/clean_mesh.h"

#include <catch2/catch.hpp>

using lsgrain::cleanMesh;
using lsgrain::Mesh;
using lsgrain::MeshReport;

namespace {

/// Triangle soup: every triangle with its own three vertices (as STL stores them).
Mesh soup(const Mesh& m)
{
    Mesh s;
    for (const auto& t : m.triangles) {
        const int base = int(s.vertices.size());
        for (int c : t) s.vertices.push_back(m.vertices[c]);
        s.triangles.push_back({base, base + 1, base + 2});
    }
    return s;
}

Mesh merged(const Mesh& a, const Mesh& b)
{
    Mesh m = a;
    const int base = int(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return m;
}

Mesh translated(Mesh m, const Eigen::Vector3d& d)
{
    for (auto& v : m.vertices) v += d;
    return m;
}

}  // namespace

TEST_CASE("cleanMesh welds a triangle soup into a closed solid", "[mesh]")
{
    const Mesh sphere = test::icosphere(3);
    MeshReport r;
    const Mesh out = cleanMesh(soup(sphere), "soup", {}, r);
    CHECK(r.inputVertices == 3 * sphere.triangles.size());
    CHECK(r.weldedVertices == sphere.vertices.size());
    CHECK(r.boundaryEdges == 0);
    CHECK(r.shells == 1);
    CHECK_FALSE(r.insideOutFlipped);
    // Same triangles, so the same volume to rounding.
    CHECK(r.volume == Approx(test::polyhedral(sphere, 1).volume).epsilon(1e-12));
    CHECK(out.triangles.size() == sphere.triangles.size());
}

TEST_CASE("cleanMesh flips an inside-out mesh and warns", "[mesh]")
{
    Mesh m = test::icosphere(2);
    lsgrain::flipWinding(m);
    MeshReport r;
    std::vector<std::string> warnings;
    const Mesh out = cleanMesh(m, "flipped.stl", {}, r, [&](const std::string& w) { warnings.push_back(w); });
    CHECK(r.insideOutFlipped);
    CHECK(r.volume > 0);
    CHECK(r.volume == Approx(-lsgrain::signedVolume(m)).epsilon(1e-12));
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find("flipped.stl") != std::string::npos);
}

TEST_CASE("cleanMesh re-winds single triangles that disagree with their shell", "[mesh]")
{
    Mesh m = test::icosphere(2);
    for (std::size_t t = 0; t < m.triangles.size(); t += 7) std::swap(m.triangles[t][1], m.triangles[t][2]);
    MeshReport r;
    cleanMesh(m, "mixed", {}, r);
    CHECK(r.reorientedTriangles == (m.triangles.size() + 6) / 7);
    CHECK(r.volume == Approx(test::polyhedral(test::icosphere(2), 1).volume).epsilon(1e-12));
}

TEST_CASE("cleanMesh drops triangles that repeat a vertex", "[mesh]")
{
    Mesh m = test::icosphere(2);
    m.triangles.push_back({0, 0, 1});
    m.triangles.push_back({2, 3, 2});
    MeshReport r;
    const Mesh out = cleanMesh(m, "degenerate", {}, r);
    CHECK(r.degenerateDropped == 2);
    CHECK(out.triangles.size() == m.triangles.size() - 2);
    CHECK(r.boundaryEdges == 0);
}

TEST_CASE("cleanMesh keeps an internal void as a void", "[mesh]")
{
    const Mesh outer = test::scaled(test::icosphere(3), {2, 2, 2});
    Mesh inner = test::scaled(test::icosphere(3), {0.5, 0.5, 0.5});
    for (bool innerWoundOutward : {false, true}) {
        Mesh hole = inner;
        if (!innerWoundOutward) lsgrain::flipWinding(hole);  // a correct void faces inward
        MeshReport r;
        cleanMesh(merged(outer, hole), "void", {}, r);
        CHECK(r.voidShells == 1);
        CHECK(r.shells == 2);
        // Material = outer minus void, both exact polyhedral volumes.
        CHECK(r.volume == Approx(test::polyhedral(outer, 1).volume - test::polyhedral(inner, 1).volume).epsilon(1e-12));
    }
}

TEST_CASE("cleanMesh drops tiny stray shells and refuses a second body", "[mesh]")
{
    const Mesh body = test::icosphere(2);
    std::vector<std::string> warnings;
    MeshReport r;
    // A speck of 0.1 % of the volume outside the body: dropped with a warning.
    const Mesh speck = translated(test::scaled(test::icosphere(1), {0.1, 0.1, 0.1}), {3, 0, 0});
    const Mesh out = cleanMesh(merged(body, speck), "speck", {}, r, [&](const std::string& w) { warnings.push_back(w); });
    CHECK(r.strayShellsDropped == 1);
    CHECK(out.triangles.size() == body.triangles.size());
    CHECK(warnings.size() == 1);
    // A second body of 12.5 % of the volume: an error naming the file.
    const Mesh second = translated(test::scaled(test::icosphere(2), {0.5, 0.5, 0.5}), {3, 0, 0});
    CHECK_THROWS_WITH(cleanMesh(merged(body, second), "two.stl", {}, r), Catch::Contains("two.stl") && Catch::Contains("separate"));
}

TEST_CASE("cleanMesh refuses open, empty, NaN and flat meshes with the file's name", "[mesh]")
{
    MeshReport r;
    Mesh open = test::icosphere(2);
    open.triangles.resize(open.triangles.size() - 3);
    CHECK_THROWS_WITH(cleanMesh(open, "open.stl", {}, r), Catch::StartsWith("open.stl: mesh is open") && Catch::Contains("boundary edges"));
    CHECK(r.boundaryEdges > 0);
    CHECK_THROWS_WITH(cleanMesh(Mesh{}, "empty.stl", {}, r), Catch::StartsWith("empty.stl:"));
    Mesh nan = test::icosphere(1);
    nan.vertices[5].y() = std::nan("");
    CHECK_THROWS_WITH(cleanMesh(nan, "nan.stl", {}, r), Catch::StartsWith("nan.stl:") && Catch::Contains("non-finite"));
    // A closed but flat mesh (a box of zero height) encloses nothing.
    const Mesh flat = test::box(1, 1, 0, 2);
    CHECK_THROWS_WITH(cleanMesh(flat, "flat.stl", {}, r), Catch::StartsWith("flat.stl:"));
}

TEST_CASE("windingNumber is 1 inside and 0 outside a closed mesh", "[mesh]")
{
    const Mesh s = test::icosphere(2);
    CHECK(lsgrain::windingNumber(s, s.triangles, {0.1, 0.2, -0.1}) == Approx(1.0).margin(1e-9));
    CHECK(lsgrain::windingNumber(s, s.triangles, {1.5, 0.2, -0.1}) == Approx(0.0).margin(1e-9));
}
