// readOff (mesh/read_off.h): ASCII OFF with comments, colours and polygons; every truncation and
// absurd count refused with one line (assimp 5.2 allocated gigabytes and read past its arrays on
// such files under fuzzing).
#include "support.h"

#include "lsgrain/error.h"
#include "lsgrain/mesh/read_off.h"

#include <catch2/catch.hpp>
#include <fstream>

using Catch::Matchers::Contains;

namespace {

std::string put(const std::string& name, const std::string& text)
{
    static const std::string dir = test::scratchDir("off");
    const std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// A unit cube of six quads (outward), with a comment, vertex colours and a face colour.
const std::string kCube = "COFF # a cube\n8 6 12\n"
                          "0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 0 0 0 255\n0 1 0 0 0 0 255\n"
                          "0 0 1 0 0 0 255\n1 0 1 0 0 0 255\n1 1 1 0 0 0 255\n0 1 1 0 0 0 255\n"
                          "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4 0.5 0.5 0.5\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

}  // namespace

TEST_CASE("readOff reads a cube of quads with comments and colours", "[mesh][off]")
{
    const lsgrain::Mesh m = lsgrain::readOff(put("cube.off", kCube), 2.0);
    REQUIRE(m.vertices.size() == 8);
    REQUIRE(m.triangles.size() == 12);  // six quads fanned
    CHECK(m.vertices[6].x() == 2.0);    // scaled by 2
    CHECK(m.vertices[6].z() == 2.0);
    // Divergence theorem on the fanned triangles: the (2 m)^3 cube, exact in double.
    double v = 0;
    for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
    CHECK(v == Approx(8.0).epsilon(1e-12));
    CHECK(lsgrain::looksLikeOff(put("cube.dat", kCube)));
    // Without the keyword: the counts come first.
    const lsgrain::Mesh bare = lsgrain::readOff(put("bare.off", kCube.substr(kCube.find('\n') + 1)));
    CHECK(bare.triangles.size() == 12);
    // Fuzzing: a headerless count of 8.2e12 vertices was an out-of-memory in assimp.
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("oom.off", "008200000000000 2")), Contains("oom.off: file ends before the edge count"));
}

TEST_CASE("readOff refuses every truncation, absurd counts, bad indices and binary OFF", "[mesh][off]")
{
    for (std::size_t n = 0; n + 1 < kCube.size(); ++n) {
        const std::string cut = kCube.substr(0, n);
        if (cut.find("4 3 0 4 7") != std::string::npos) continue;  // the last face whole: a complete file
        const std::string p = put("cut.off", cut);
        INFO(n);
        try {
            lsgrain::readOff(p);
            FAIL("accepted a file cut at byte " << n);
        } catch (const lsgrain::Error& e) {
            CHECK(std::string(e.what()).find('\n') == std::string::npos);
            CHECK_THAT(e.what(), Contains("cut.off: "));
        }
    }
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("big.off", "OFF\n2147483648 1 0\n0 0 0\n")), Contains("do not fit in the file"));
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("bigface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n99999999999 0 1 2\n")),
                        Contains("file ends inside face 0"));
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")),
                        Contains("face 0 of 1 refers to vertex 3, file has 3"));
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("neg.off", "OFF\n3 -1 0\n")), Contains("bad face count"));
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("bin.off", "OFF BINARY\n")), Contains("binary OFF is not supported"));
    REQUIRE_THROWS_WITH(lsgrain::readOff(put("word.off", "OFF\n3 1 0\n0 0 x\n1 0 0\n0 1 0\n3 0 1 2\n")), Contains("bad number 'x' in vertex 0 of 3"));
}
