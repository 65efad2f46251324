// readPly: our PLY reader (ascii, both binary byte orders, any numeric type), its refusals, and
// round trips of our own PLY writers (saveMesh, writePlyWithScalars).
#include "support.h"

#include "lsgrain/io/ply_scalars.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/mesh/read_ply.h"
#include "lsgrain/mesh/save_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("lsgrain_test_ply_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

std::string put(const std::string& name, const std::string& bytes)
{
    const std::string p = scratch(name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

const char* kAscii = "ascii";
const char* kLittle = "binary_little_endian";
const char* kBig = "binary_big_endian";

/// Writes PLY values by type name, independently of the reader: ascii text or binary bytes.
struct Writer {
    std::string format;
    std::string eol = "\n";
    std::string s;

    Writer& operator()(const std::string& type, double v)
    {
        if (format == kAscii) {
            std::ostringstream o;
            o << std::setprecision(17) << v << ' ';
            s += o.str();
            return *this;
        }
        std::uint64_t u;
        int n = 4;
        if (type == "float" || type == "float32") {
            const float f = float(v);
            std::uint32_t w;
            std::memcpy(&w, &f, 4);
            u = w;
        } else if (type == "double" || type == "float64") {
            std::memcpy(&u, &v, 8);
            n = 8;
        } else {
            u = std::uint64_t(std::int64_t(v));
            n = type.find("char") != std::string::npos || type.find("int8") != std::string::npos    ? 1
                : type.find("short") != std::string::npos || type.find("int16") != std::string::npos ? 2
                                                                                                     : 4;
        }
        for (int i = 0; i < n; ++i) s += char((u >> (8 * (format == kBig ? n - 1 - i : i))) & 0xff);
        return *this;
    }
    void end()
    {
        if (format == kAscii) s += eol;
    }
};

/// "ply", the format line, `body` (lines ending in \n) and end_header, with line ends `eol`.
std::string header(const std::string& format, std::string body, const std::string& eol = "\n")
{
    body = "ply\nformat " + format + " 1.0\n" + body + "end_header\n";
    std::string out;
    for (char c : body) out += c == '\n' ? eol : std::string(1, c);
    return out;
}

using V = std::vector<std::array<double, 3>>;
using F = std::vector<std::vector<int>>;
const V kTetV = {{1, 2, 3}, {41, 2, 3}, {1, 52, 3}, {1, 2, 63}};
const F kTetF = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string plyFile(const std::string& format, const V& v, const F& f, const std::string& vt = "float",
                    const std::string& ct = "uchar", const std::string& it = "int", const std::string& eol = "\n")
{
    Writer w{format, eol};
    w.s = header(format,
                 "element vertex " + std::to_string(v.size()) + "\nproperty " + vt + " x\nproperty " + vt +
                     " y\nproperty " + vt + " z\nelement face " + std::to_string(f.size()) + "\nproperty list " +
                     ct + " " + it + " vertex_indices\n",
                 eol);
    for (const auto& p : v) w(vt, p[0])(vt, p[1])(vt, p[2]).end();
    for (const auto& face : f) {
        w(ct, double(face.size()));
        for (int i : face) w(it, i);
        w.end();
    }
    return w.s;
}

/// Exact comparison: every value written is representable in the type written.
void checkMesh(const lsgrain::Mesh& m, const V& v, const F& tris, double scale = 1.0)
{
    REQUIRE(m.vertices.size() == v.size());
    REQUIRE(m.triangles.size() == tris.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int a = 0; a < 3; ++a) CHECK(m.vertices[i][a] == scale * v[i][a]);
    for (std::size_t t = 0; t < tris.size(); ++t)
        CHECK(m.triangles[t] == (std::array<int, 3>{tris[t][0], tris[t][1], tris[t][2]}));
}

std::string errorOf(const std::string& path)
{
    try {
        lsgrain::readPly(path);
    } catch (const lsgrain::Error& e) {
        return e.what();
    }
    return "(accepted)";
}

/// Refused with one line "PATH: ..." containing `what` (or `orWhat`).
void checkRefused(const std::string& path, const std::string& what, const std::string& orWhat = "")
{
    const std::string msg = errorOf(path);
    INFO(msg);
    CHECK(msg.rfind(path + ": ", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
    CHECK((msg.find(what) != std::string::npos || (!orWhat.empty() && msg.find(orWhat) != std::string::npos)));
}

}  // namespace

TEST_CASE("readPly reads ascii and both binary byte orders with every numeric type", "[mesh][ply]")
{
    const char* types[] = {"char",  "uchar",  "short",  "ushort", "int",    "uint",    "float",   "double",
                           "int8",  "uint8",  "int16",  "uint16", "int32",  "uint32",  "float32", "float64"};
    const char* counts[] = {"uchar", "char", "ushort", "short", "uint", "int", "uint8", "int32"};
    const char* indices[] = {"int", "uint", "short", "ushort", "uchar", "int32", "uint16", "int8"};
    int k = 0;
    for (const char* format : {kAscii, kLittle, kBig})
        for (const std::string vt : types) {
            const bool isFloat = vt.find("float") != std::string::npos || vt == "double";
            const bool isSigned = !isFloat && vt[0] != 'u';
            V v = kTetV;  // negatives for signed types, fractions for floating ones
            for (auto& p : v)
                for (double& x : p) x += isFloat ? 0.25 : isSigned ? -50 : 0;
            INFO(format << " " << vt << " " << counts[k % 8] << " " << indices[k % 8]);
            const auto path = put("types.ply", plyFile(format, v, kTetF, vt, counts[k % 8], indices[k % 8]));
            ++k;
            checkMesh(lsgrain::readPly(path, 1e-3), v, kTetF, 1e-3);
        }
}

TEST_CASE("readPly: binary data whose first byte is whitespace (assimp misread these)", "[mesh][ply]")
{
    // -0.02f is 0a d7 a3 bc little-endian: the first vertex of an asperity output started so.
    std::uint32_t bits;
    const float m002 = -0.02f;
    std::memcpy(&bits, &m002, 4);
    for (const char* format : {kLittle, kBig})
        for (unsigned byte : {0x0au, 0x20u, 0x09u, 0x0du, 0x0bu, 0x0cu}) {
            const std::uint32_t b = format == kLittle ? (bits & ~0xffu) | byte : (byte << 24) | 0x3456u;
            float x0;
            std::memcpy(&x0, &b, 4);
            V v = kTetV;
            v[0][0] = x0;
            const std::string bytes = plyFile(format, v, kTetF);
            const std::size_t data = bytes.find("end_header\n") + 11;
            INFO(format << " first byte " << byte);
            REQUIRE(static_cast<unsigned char>(bytes[data]) == byte);
            checkMesh(lsgrain::readPly(put("ws.ply", bytes)), v, kTetF);
            // By extension in any case, or by the first line whatever the extension.
            for (const char* name : {"ws.PLY", "ws.dat", "ws.stl"})
                checkMesh(lsgrain::readMeshFile(put(name, bytes)), v, kTetF);
        }
}

TEST_CASE("readPly fan-triangulates polygons and drops faces of fewer than 3 vertices", "[mesh][ply]")
{
    // Cube [-1,1]^3 as six outward quads: volume 8.
    const V v = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
    const F quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    F tris;
    for (const auto& q : quads) tris.push_back({q[0], q[1], q[2]}), tris.push_back({q[0], q[2], q[3]});
    for (const char* format : {kAscii, kLittle, kBig}) {
        INFO(format);
        const auto path = put("cube.ply", plyFile(format, v, quads));
        checkMesh(lsgrain::readPly(path), v, tris);
        CHECK(lsgrain::loadMesh(path).report.volume == Approx(8.0).epsilon(1e-12));
        // A pentagon, an edge, a point and an empty face.
        const auto poly = put("poly.ply", plyFile(format, v, {{0, 1, 2, 3, 4}, {5, 6}, {7}, {}}));
        checkMesh(lsgrain::readPly(poly), v, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
    }
}

TEST_CASE("readPly skips other properties (lists too) and other elements, comments, CRLF header", "[mesh][ply]")
{
    for (const char* format : {kAscii, kLittle, kBig})
        for (const std::string eol : {"\n", "\r\n"}) {
            INFO(format << (eol == "\n" ? " LF" : " CRLF"));
            Writer w{format, eol};
            w.s = header(format,
                         "comment made by a test\nobj_info scanner 1\n"
                         "element camera 1\nproperty float view_px\nproperty double view_py\n"
                         "element vertex 4\nproperty uchar red\nproperty float x\nproperty list uchar float wts\n"
                         "property double y\nproperty float nx\nproperty float z\nproperty int16 flags\n"
                         "element face 4\nproperty uchar flag\nproperty list uchar int vertex_indices\n"
                         "property list ushort float texcoord\n"
                         "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
                         "element material 1\nproperty list uint uchar name\n",
                         eol);
            w("float", 7)("double", 8).end();
            V v = kTetV;
            v[0][0] = -0.02f;  // x is float32: a value it holds exactly
            for (const auto& p : v) w("uchar", 200)("float", p[0])("uchar", 2)("float", 1)("float", 2)(
                                         "double", p[1])("float", 0.5)("float", p[2])("int16", -3).end();
            for (const auto& f : kTetF) {
                w("uchar", 1)("uchar", 3)("int", f[0])("int", f[1])("int", f[2])("ushort", 2)("float", 0.1)("float", 0.9);
                w.end();
            }
            w("int", 0)("int", 1).end();
            w("int", 2)("int", 3).end();
            w("uint", 3)("uchar", 65)("uchar", 66)("uchar", 67).end();
            checkMesh(lsgrain::readPly(put("extra.ply", w.s)), v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
            // Plain tetrahedron with these line ends, first vertex -0.02f (0x0a right after end_header).
            V t = kTetV;
            t[0][0] = -0.02f;
            checkMesh(lsgrain::readPly(put("eol.ply", plyFile(format, t, kTetF, "float", "uchar", "int", eol))), t, kTetF);
        }
}

TEST_CASE("readPly refuses every truncation of a small file with one line", "[mesh][ply]")
{
    for (const char* format : {kAscii, kLittle, kBig}) {
        const std::string full = plyFile(format, kTetV, kTetF, "float", "uchar", "int");
        const std::size_t dataStart = full.find("end_header\n") + 11;
        // ascii lines end in " \n" here: dropping those two leaves a complete file.
        const std::size_t last = format == kAscii ? full.size() - 2 : full.size();
        for (std::size_t n = 0; n < last; ++n) {
            INFO(format << " cut at " << n << " of " << full.size());
            const auto path = put("cut.ply", full.substr(0, n));
            if (n == 0) checkRefused(path, "file is empty");
            else if (n + 1 < dataStart) checkRefused(path, "header", "not a PLY file");
            else checkRefused(path, "file ends inside", "file too short for");
            // The loader the commands use: an Error, never a crash.
            CHECK_THROWS_AS(lsgrain::loadMesh(path), lsgrain::Error);
        }
        checkMesh(lsgrain::readPly(put("cut.ply", full.substr(0, last))), kTetV, kTetF);
    }
    // Where: vertex 2 of 4 (12 bytes each) holds bytes 24..35 of the data.
    const std::string le = plyFile(kLittle, kTetV, kTetF);
    const std::size_t d = le.find("end_header\n") + 11;
    checkRefused(put("cut2.ply", le.substr(0, d + 30)), "file ends inside vertex 2 of 4");
    checkRefused(put("cut3.ply", le.substr(0, d + 48 + 13 * 2 + 5)), "file ends inside face 2 of 4");
}

TEST_CASE("readPly refuses absurd counts before allocating", "[mesh][ply]")
{
    const std::string body = plyFile(kLittle, kTetV, kTetF);
    const std::string data = body.substr(body.find("end_header\n") + 11);  // 48 + 52 bytes
    auto withHeader = [&](const std::string& format, const std::string& h) { return header(format, h) + data; };
    const std::string vprops = "property float x\nproperty float y\nproperty float z\n";
    const std::string fprops = "property list uchar int vertex_indices\n";
    // 2^31 faces would reserve 24 GiB of triangles: refused from the byte count.
    checkRefused(put("c1.ply", withHeader(kLittle, "element vertex 4\n" + vprops + "element face 2147483648\n" + fprops)),
                 "file too short for face count 2147483648 (52 bytes left)");
    checkRefused(put("c2.ply", withHeader(kLittle, "element vertex 2147483648\n" + vprops + "element face 4\n" + fprops)),
                 "2147483648 vertices, too many");
    checkRefused(put("c3.ply", withHeader(kBig, "element vertex 2147483647\n" + vprops + "element face 4\n" + fprops)),
                 "file ends inside vertex 8 of 2147483647");  // 100 bytes hold 8 vertices of 12
    checkRefused(put("c4.ply", withHeader(kAscii, "element vertex 2147483647\n" + vprops + "element face 4\n" + fprops)),
                 "file too short for vertex count 2147483647 (100 bytes left)");
    checkRefused(put("c5.ply", withHeader(kLittle, "element junk 9999999999999999999\nproperty float a\n"
                                                   "element vertex 4\n" + vprops + "element face 4\n" + fprops)),
                 "file ends inside junk 25 of 9999999999999999999");  // 4-byte items
    checkRefused(put("c6.ply", withHeader(kLittle, "element vertex 99999999999999999999\n" + vprops)), "bad element line");
    // A list length of 2^32-1 entries.
    Writer w{kLittle};
    w.s = header(kLittle, "element vertex 4\n" + vprops + "element face 1\nproperty list uint int vertex_indices\n");
    for (const auto& p : kTetV) w("float", p[0])("float", p[1])("float", p[2]);
    w("uint", 4294967295.0)("int", 0)("int", 1)("int", 2);
    checkRefused(put("c7.ply", w.s), "file ends inside face 0 of 1");
}

TEST_CASE("readPly refuses bad headers, numbers and indices with one line", "[mesh][ply]")
{
    const std::string v3 = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
    const std::pair<std::string, std::string> cases[] = {
        {"plx\nformat ascii 1.0\nend_header\n", "not a PLY file"},
        {"ply\nformat ascii 1.0\n" + v3, "no end_header"},
        {"ply\n" + v3 + "end_header\n0 0 0\n", "no format line"},
        {"ply\nformat binary_middle_endian 1.0\nend_header\n", "line 2: unknown format 'binary_middle_endian'"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "line 3: property before any element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", "unknown property type 'float128'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\nend_header\n", "bad list count type 'float'"},
        {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "line 3: bad element line"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float\nend_header\n", "property has no name"},
        {"ply\nformat ascii 1.0\nfrobnicate\nend_header\n", "unknown keyword 'frobnicate'"},
        {"ply\nformat ascii 1.0\nelement face 0\nend_header\n", "no vertex element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", "lacks x, y or z"},
        {"ply\nformat ascii 1.0\n" + v3 + "element face 1\nproperty list uchar int idx\nend_header\n0 0 0\n1 0\n",
         "face element has no vertex_indices list"},
        {"ply\nformat ascii 1.0\n" + v3 + v3 + "end_header\n", "two 'vertex' elements"},
    };
    int k = 0;
    for (const auto& [text, what] : cases) checkRefused(put("h" + std::to_string(k++) + ".ply", text), what);

    const std::string ascii = plyFile(kAscii, kTetV, kTetF);
    std::string badNumber = ascii;
    badNumber.replace(badNumber.find("\n41 ") + 1, 2, "4x");
    checkRefused(put("n1.ply", badNumber), "bad number '4x' in vertex 1 of 4");
    checkRefused(put("i1.ply", plyFile(kLittle, kTetV, {{0, 2, 1}, {0, 1, 3}, {0, 3, 4}})),
                 "face 2 of 3 refers to vertex 4, file has 4 vertices");
    checkRefused(put("i2.ply", plyFile(kBig, kTetV, {{0, 2, -1}})), "face 0 of 1 refers to vertex -1");
    std::string half = ascii;
    half.replace(half.rfind("\n3 1 2 3") + 7, 1, "2.5");
    checkRefused(put("i3.ply", half), "face 3 of 4 refers to vertex 2.5");
    // A negative list length (signed count type).
    Writer w{kLittle};
    w.s = header(kLittle, v3 + "element face 1\nproperty list char int vertex_indices\n");
    w("float", 0)("float", 0)("float", 0)("char", -2);
    checkRefused(put("l2.ply", w.s), "bad list length -2 in face 0 of 1");
    // Non-finite coordinates are read as they are; cleanMesh refuses them.
    std::string nan = ascii;
    nan.replace(nan.find("\n41 ") + 1, 2, "nan");
    const auto nanPath = put("nan.ply", nan);
    CHECK(std::isnan(lsgrain::readPly(nanPath).vertices[1].x()));
    CHECK_THROWS_WITH(lsgrain::loadMesh(nanPath), Catch::StartsWith(nanPath) && Catch::Contains("non-finite"));
    // A vertex element but no faces: the loader says so.
    const auto noFaces = put("nofaces.ply", "ply\nformat ascii 1.0\n" + v3 + "end_header\n1 2 3\n");
    CHECK(lsgrain::readPly(noFaces).vertices.size() == 1);
    CHECK_THROWS_WITH(lsgrain::readMeshFile(noFaces), noFaces + ": file holds no triangles");
}

TEST_CASE("readPly round-trips saveMesh and writePlyWithScalars (asperity output) files", "[mesh][ply]")
{
    // Particle-sized, first vertex at x = -0.02 m: as float32 little-endian its first byte is 0x0a.
    lsgrain::Mesh m = test::scaled(test::icosphere(2), {0.03, 0.02, 0.01});
    const double dx = -0.02 - m.vertices[0].x();
    for (auto& p : m.vertices) p.x() += dx;
    const double volume = test::polyhedral(m, 1).volume;
    std::vector<double> curvature, ra;
    for (const auto& p : m.vertices) curvature.push_back(1.0 / (0.01 + p.norm())), ra.push_back(0.01 + p.norm());

    const std::string saved = scratch("saved.ply").string(), asperity = scratch("asperity.ply").string();
    lsgrain::saveMesh(m, saved);
    lsgrain::writePlyWithScalars(asperity, m, {{"curvature", curvature}, {"r_a", ra}});
    for (const std::string& path : {saved, asperity}) {
        INFO(path);
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        CHECK(static_cast<unsigned char>(bytes[bytes.find("end_header\n") + 11]) == 0x0a);
        const lsgrain::Mesh r = lsgrain::readPly(path);
        REQUIRE(r.vertices.size() == m.vertices.size());
        REQUIRE(r.triangles == m.triangles);
        // The files store float32: each coordinate within float rounding (half an ulp, 2^-24 relative).
        for (std::size_t i = 0; i < m.vertices.size(); ++i)
            for (int a = 0; a < 3; ++a)
                CHECK(std::abs(r.vertices[i][a] - m.vertices[i][a]) <= 0x1p-24 * std::abs(m.vertices[i][a]));
        // And through the loader the commands use (asperity's output read back by shape).
        CHECK(lsgrain::loadMesh(path).report.volume == Approx(volume).epsilon(1e-6));
    }
}
