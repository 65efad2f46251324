// Mesh files: every supported reader, units, writer round trips, refusals.
#include "support.h"

#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/mesh/save_mesh.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("lsgrain_test_io_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

void writeText(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

/// A unit-ish tetrahedron (0,0,0),(a,0,0),(0,a,0),(0,0,a): volume a^3/6, outward wound.
const std::vector<std::array<double, 3>> kTetV = {{0, 0, 0}, {30, 0, 0}, {0, 30, 0}, {0, 0, 30}};
const std::vector<std::array<int, 3>> kTetF = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string asciiStl()
{
    std::string s = "solid tet\n";
    for (auto f : kTetF) {
        s += " facet normal 0 0 0\n  outer loop\n";
        for (int c : f)
            s += "   vertex " + std::to_string(kTetV[c][0]) + " " + std::to_string(kTetV[c][1]) + " " +
                 std::to_string(kTetV[c][2]) + "\n";
        s += "  endloop\n endfacet\n";
    }
    return s + "endsolid tet\n";
}

std::string obj()
{
    std::string s;
    for (auto v : kTetV) s += "v " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    for (auto f : kTetF) s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
    return s;
}

std::string ply()
{
    std::string s = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
    for (auto v : kTetV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    for (auto f : kTetF) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    return s;
}

std::string off()
{
    std::string s = "OFF\n4 4 0\n";
    for (auto v : kTetV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    for (auto f : kTetF) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    return s;
}

}  // namespace

TEST_CASE("loadMesh reads ASCII STL, OBJ, PLY and OFF with units", "[mesh][io]")
{
    const double exact = 30.0 * 30.0 * 30.0 / 6.0;  // in file units^3
    for (auto [name, text] : {std::pair<const char*, std::string>{"tet.stl", asciiStl()},
                              {"tet.obj", obj()}, {"tet.ply", ply()}, {"tet.off", off()}}) {
        INFO(name);
        const fs::path p = scratch(name);
        writeText(p, text);
        lsgrain::MeshLoadOptions o;
        o.units = lsgrain::LengthUnit::mm;
        const auto lm = lsgrain::loadMesh(p.string(), o);
        CHECK(lm.mesh.vertices.size() == 4);
        CHECK(lm.mesh.triangles.size() == 4);
        // mm -> m: volume scales by 1e-9; file values are exact in float.
        CHECK(lm.report.volume == Approx(exact * 1e-9).epsilon(1e-12));
    }
}

TEST_CASE("units: a size that suggests the other unit warns, an absurd one fails", "[mesh][io]")
{
    const fs::path p = scratch("tet_units.obj");
    writeText(p, obj());
    std::vector<std::string> w;
    lsgrain::loadMesh(p.string(), {}, [&](const std::string& s) { w.push_back(s); });  // 30 "m" tetrahedron
    REQUIRE(w.size() == 1);
    CHECK(w[0].find("--units mm") != std::string::npos);
    lsgrain::MeshLoadOptions tiny;
    tiny.units = lsgrain::LengthUnit::mm;
    // Scale the file down so the particle is 1e-8 m across in mm units: not a particle.
    lsgrain::Mesh m = test::scaled(test::icosphere(1), {1e-5, 1e-5, 1e-5});
    const fs::path q = scratch("speck.stl");
    lsgrain::saveMesh(m, q.string());
    CHECK_THROWS_WITH(lsgrain::loadMesh(q.string(), tiny), Catch::StartsWith(q.string()) && Catch::Contains("not a particle size"));
}

TEST_CASE("saveMesh round-trips STL, OBJ and PLY through assimp", "[mesh][io]")
{
    const lsgrain::Mesh m = test::scaled(test::icosphere(2), {0.03, 0.02, 0.01});
    const double v = test::polyhedral(m, 1).volume;
    for (const char* ext : {".stl", ".obj", ".ply"}) {
        INFO(ext);
        const fs::path p = scratch(std::string("round") + ext);
        lsgrain::saveMesh(m, p.string());
        const auto lm = lsgrain::loadMesh(p.string());
        CHECK(lm.mesh.triangles.size() == m.triangles.size());
        CHECK(lm.report.reorientedTriangles == 0);
        CHECK_FALSE(lm.report.insideOutFlipped);
        // Files store float32: relative volume error ~1e-7.
        CHECK(lm.report.volume == Approx(v).epsilon(1e-6));
    }
    CHECK_THROWS_WITH(lsgrain::saveMesh(m, scratch("x.xyz").string()), Catch::Contains("unknown mesh format"));
}

TEST_CASE("saveMesh: a binary STL's header names what it holds, and it still reads", "[mesh][io]")
{
    const lsgrain::Mesh m = test::scaled(test::icosphere(1), {0.02, 0.02, 0.02});
    auto header = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        std::string h(80, '\0');
        f.read(h.data(), 80);
        return h;
    };
    const fs::path named = scratch("named.stl"), plain = scratch("plain.stl");
    lsgrain::saveMesh(m, named.string(), "lsgrain ballast_000 A10.0, metres");
    lsgrain::saveMesh(m, plain.string());
    // 80 bytes, space-padded; never "solid..." (readers would take it for ASCII STL).
    CHECK(header(named) == std::string("lsgrain ballast_000 A10.0, metres").append(80 - 33, ' '));
    CHECK(header(plain).rfind("lsgrain mesh, metres", 0) == 0);
    CHECK(lsgrain::loadMesh(named.string()).mesh.triangles.size() == m.triangles.size());
}

TEST_CASE("loadMesh refuses missing, empty and garbage files with one line naming them", "[mesh][io]")
{
    CHECK_THROWS_WITH(lsgrain::loadMesh(scratch("missing.stl").string()), Catch::Contains("missing.stl: no such file"));
    const fs::path e = scratch("empty.stl");
    writeText(e, "");
    CHECK_THROWS_WITH(lsgrain::loadMesh(e.string()), Catch::Contains("empty.stl: file is empty"));
    const fs::path g = scratch("garbage.stl");
    std::string junk;
    for (int i = 0; i < 999; ++i) junk += char((i * 7919) % 251);
    writeText(g, junk);
    try {
        lsgrain::loadMesh(g.string());
        FAIL("garbage accepted");
    } catch (const lsgrain::Error& err) {
        const std::string msg = err.what();
        CHECK(msg.rfind(g.string(), 0) == 0);
        CHECK(msg.find('\n') == std::string::npos);
    }
}
