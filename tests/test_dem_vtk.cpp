// VTK snapshots (dem/vtk_snapshots.h): the .vtp files parse back to the bodies' world-space
// meshes and the contacts, by an independent reader written here, and by VTK's own XML reader
// (python3-vtk9) when it is installed.
#include "dem_support.h"
#include "lsgrain/dem/vtk_snapshots.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <zlib.h>

using namespace lsgrain;

namespace {

/// The bytes of one appended array: raw (UInt64 size, bytes), or VTK's vtkZLibDataCompressor
/// blocks (UInt64 header: blocks, block size, last block size, compressed sizes; zlib streams).
std::vector<char> arrayBytes(const char* p, bool compressed)
{
    auto u64 = [](const char* q) { std::uint64_t x; std::memcpy(&x, q, 8); return x; };
    if (!compressed) return std::vector<char>(p + 8, p + 8 + u64(p));
    const std::uint64_t n = u64(p), block = u64(p + 8), last = u64(p + 16);
    std::vector<char> out;
    const char* z = p + 24 + 8 * n;
    for (std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t csize = u64(p + 24 + 8 * k);
        uLongf size = uLongf(k + 1 == n ? last : block);
        const std::size_t at = out.size();
        out.resize(at + size);
        REQUIRE(uncompress(reinterpret_cast<Bytef*>(out.data() + at), &size, reinterpret_cast<const Bytef*>(z), uLong(csize)) == Z_OK);
        REQUIRE(size == (k + 1 == n ? last : block));
        z += csize;
    }
    return out;
}

/// Minimal reader of our appended .vtp (raw or zlib-compressed): arrays by name (as doubles), piece counts.
struct Vtp {
    std::map<std::string, std::vector<double>> arrays;
    long points = 0, polys = 0, lines = 0;
};

Vtp readVtp(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::size_t start = all.find("<AppendedData encoding=\"raw\">");
    REQUIRE(start != std::string::npos);
    const std::size_t data = all.find('_', start) + 1;
    const std::string header = all.substr(0, start);
    const bool compressed = header.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos;
    Vtp v;
    std::smatch m;
    REQUIRE(std::regex_search(header, m, std::regex("NumberOfPoints=\"(\\d+)\".*NumberOfLines=\"(\\d+)\".*NumberOfPolys=\"(\\d+)\"")));
    v.points = std::stol(m[1]), v.lines = std::stol(m[2]), v.polys = std::stol(m[3]);
    const std::regex tag("type=\"(\\w+)\" Name=\"(\\w+)\" NumberOfComponents=\"\\d+\" format=\"appended\" offset=\"(\\d+)\"");
    for (auto it = std::sregex_iterator(header.begin(), header.end(), tag); it != std::sregex_iterator(); ++it) {
        const std::string type = (*it)[1], name = (*it)[2];
        const std::size_t off = data + std::stoul((*it)[3]);
        const std::vector<char> raw = arrayBytes(all.data() + off, compressed);
        const std::size_t bytes = raw.size();
        std::vector<double> out;
        const char* p = raw.data();
        const std::size_t size = type == "Int32" || type == "Float32" ? 4 : 8;
        // memcpy: the appended data is not aligned for the element type (UB through a cast pointer).
        auto at = [&](auto x, std::size_t k) { std::memcpy(&x, p + k * sizeof x, sizeof x); return double(x); };
        for (std::size_t k = 0; k < bytes / size; ++k) {
            if (type == "Float64") out.push_back(at(double(0), k));
            else if (type == "Float32") out.push_back(at(float(0), k));
            else if (type == "Int64") out.push_back(at(std::int64_t(0), k));
            else out.push_back(at(std::int32_t(0), k));
        }
        v.arrays[name] = out;
    }
    return v;
}

}  // namespace

TEST_CASE("VTK snapshots: bodies in world space, contacts as lines with forces, a .pvd time series", "[dem]")
{
    const double R = 0.01;
    const auto s = test::shapeOf(*test::sphereGrid(R), 500);
    SimulationOptions o;
    o.dt = 1e-6;
    o.initialOverlap = 0.2;
    Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
    Body a, b;
    a.x = Eigen::Vector3d(0.1, 0.2, R - 1e-4);  // resting 0.1 mm into the floor
    b.x = a.x + Eigen::Vector3d(2 * R - 2e-4, 0, 0);
    b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
    b.v = Eigen::Vector3d(0.5, 0, 0);
    sim.addBody(a), sim.addBody(b);
    Wall w;
    w.area = 0.04;
    sim.addWall(w);
    sim.computeForces();
    const auto dir = std::filesystem::temp_directory_path() / "lsgrain-test-vtk";
    std::filesystem::remove_all(dir);
    VtkSnapshots out(dir.string(), sim.shapes(), 0.0);  // every voxel's polygon: vertices on the zero level
    const VtkSnapshots adaptive((dir / "adaptive").string(), sim.shapes());
    std::printf("VTK snapshots: %zu triangles per sphere, %zu with the default adaptivity\n", out.triangles(), adaptive.triangles());
    CHECK(adaptive.triangles() < out.triangles() / 2);
    out.write(sim);
    sim.run(10);
    out.write(sim);

    const Vtp bodies = readVtp((dir / "bodies_000001.vtp").string());
    const auto& P = bodies.arrays.at("points");
    // Compact: Float32 points, Int32 cells, zlib. Uncompressed it would hold 12 bytes a
    // point for each of points and velocities and 4 x 3 + 4 + 4 + 4 a triangle.
    const double fileBytes = double(std::filesystem::file_size(dir / "bodies_000001.vtp"));
    const double rawBytes = 24.0 * double(bodies.points) + 24.0 * double(bodies.polys);
    std::printf("VTK snapshots: bodies file %.1f kB for 2 bodies (%.1f kB a body), %.2f of its uncompressed size\n", fileBytes / 1e3,
                fileBytes / 2e3, fileBytes / rawBytes);
    CHECK(fileBytes < rawBytes);
    REQUIRE(P.size() == std::size_t(3 * bodies.points));
    REQUIRE(bodies.arrays.at("body").size() == std::size_t(bodies.polys));
    // Each body's vertices lie on its sphere (the mesh of the zero level, within 0.1 voxel).
    double worst = 0;
    const long half = bodies.points / 2;
    for (long k = 0; k < bodies.points; ++k) {
        const Eigen::Vector3d x(P[3 * k], P[3 * k + 1], P[3 * k + 2]);
        worst = std::max(worst, std::abs((x - sim.bodies()[k < half ? 0 : 1].x).norm() - R));
    }
    CHECK(worst < 0.1 * R / 25);  // (Float32 positions: 1e-7 relative, far below)
    // The second body's velocity field is v + w x r at its vertices.
    const long k = bodies.points - 1;
    const Body& last = sim.bodies()[1];
    const Eigen::Vector3d u = last.v + last.w.cross(Eigen::Vector3d(P[3 * k], P[3 * k + 1], P[3 * k + 2]) - last.x);
    // Float32 in the file: 7 digits.
    for (int c = 0; c < 3; ++c) CHECK(bodies.arrays.at("velocity_m_per_s")[std::size_t(3 * k + c)] == Approx(u[c]).epsilon(1e-6).margin(1e-9));

    const Vtp contacts = readVtp((dir / "contacts_000001.vtp").string());
    REQUIRE(contacts.lines == long(sim.contacts().size()));
    REQUIRE(contacts.lines == 3);  // a-floor, b-floor, a-b
    for (std::size_t k = 0; k < sim.contacts().size(); ++k)
        CHECK(contacts.arrays.at("normal_force_N")[k] == Approx(sim.contacts()[k].fn.norm()));
    const Vtp walls = readVtp((dir / "walls_000001.vtp").string());
    CHECK(walls.polys == 1);
    CHECK(walls.arrays.at("normal_stress_Pa")[0] == Approx(sim.walls()[0].stress()));
    CHECK(sim.walls()[0].stress() > 0);

    std::ifstream pvd(dir / "contacts.pvd");
    const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
    CHECK(text.find("file=\"contacts_000000.vtp\"") != std::string::npos);
    CHECK(text.find("file=\"contacts_000001.vtp\"") != std::string::npos);

    // VTK's own reader, where installed: vtkmodules is in both python3-vtk9 and python3-paraview
    // (which conflict; setup.sh installs the first only where the second is absent).
    if (std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' >/dev/null 2>&1") == 0) {
        auto vtkReads = [&](const std::string& file, long points, long cells, bool lines) {
            const std::string py = "/usr/bin/python3 -c \"import sys\nfrom vtkmodules.vtkIOXML import vtkXMLPolyDataReader\nr=vtkXMLPolyDataReader()\nr.SetFileName('" +
                                   (dir / file).string() + "')\nr.Update()\no=r.GetOutput()\nsys.exit(0 if o.GetNumberOfPoints()==" +
                                   std::to_string(points) + " and o.GetNumberOf" + (lines ? "Lines" : "Polys") + "()==" +
                                   std::to_string(cells) + " else 1)\"";
            return std::system(py.c_str()) == 0;
        };
        CHECK(vtkReads("contacts_000001.vtp", contacts.points, contacts.lines, true));
        CHECK(vtkReads("bodies_000001.vtp", bodies.points, bodies.polys, false));
        std::printf("VTK snapshots: python3-vtk read %ld points, %ld triangles\n", bodies.points, bodies.polys);
    } else {
        std::printf("VTK snapshots: neither python3-vtk9 nor python3-paraview installed, VTK's reader not tried (our parser only)\n");
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("VTK snapshots: the six walls of a box are drawn as its faces, spanning the box", "[dem]")
{
    // Was: each wall a square of its face's area, centred on the bodies, so side walls stuck out of
    // the platens of a flat box and did not meet. Box 0.257 x 0.234 x 0.068 m, as at the
    // end of the small example's shear.
    const double R = 0.01;
    const auto s = test::shapeOf(*test::sphereGrid(R), 300);
    SimulationOptions o;
    o.dt = 1e-6;
    Simulation sim({s}, std::make_shared<LinearContactLaw>(LinearLawParams{}), o);
    Body a;
    a.x = Eigen::Vector3d(0.1, 0.1, 0.03);
    sim.addBody(a);
    const Eigen::Vector3d lo(0, 0, 0), hi(0.257, 0.234, 0.068);
    for (int k = 0; k < 6; ++k) {
        Wall w;
        const int axis = k / 2;
        w.normal = Eigen::Vector3d::Unit(axis) * (k % 2 == 0 ? 1.0 : -1.0);
        w.point = k % 2 == 0 ? lo : hi;
        w.area = (hi - lo)[(axis + 1) % 3] * (hi - lo)[(axis + 2) % 3];
        sim.addWall(w);
    }
    const auto dir = std::filesystem::temp_directory_path() / "lsgrain-test-vtk-box";
    std::filesystem::remove_all(dir);
    VtkSnapshots out(dir.string(), sim.shapes());
    out.write(sim);
    const Vtp walls = readVtp((dir / "walls_000000.vtp").string());
    REQUIRE(walls.polys == 6);
    const auto& P = walls.arrays.at("points");
    REQUIRE(P.size() == 6 * 4 * 3);
    for (int w = 0; w < 6; ++w) {
        const int axis = w / 2;
        for (int v = 0; v < 4; ++v)
            for (int c = 0; c < 3; ++c) {
                const double x = P[std::size_t(12 * w + 3 * v + c)];
                // Float32 in the file: 1e-7 relative of 0.26 m.
                if (c == axis) CHECK(x == Approx(w % 2 == 0 ? lo[c] : hi[c]).margin(1e-7));
                else CHECK((std::abs(x - lo[c]) < 1e-7 || std::abs(x - hi[c]) < 1e-7));
            }
    }
    // The bounds of all wall corners are the box.
    for (int c = 0; c < 3; ++c) {
        double mn = 1e9, mx = -1e9;
        for (std::size_t k = std::size_t(c); k < P.size(); k += 3) mn = std::min(mn, P[k]), mx = std::max(mx, P[k]);
        CHECK(mn == Approx(lo[c]).margin(1e-7));
        CHECK(mx == Approx(hi[c]).margin(1e-7));
    }
    std::filesystem::remove_all(dir);
}
