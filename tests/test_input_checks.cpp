// Inputs the library refuses or repairs before work: files that are not regular files, level sets
// with OpenVDB's default 3-voxel band (widened), APSS on coincident points (bounded, stoppable),
// FireyFlow's and levelSetToMesh's arguments, generator sizes, OBJ files without faces.
#include "support.h"

#include "lsgrain/abrasion/abrade_files.h"
#include "lsgrain/abrasion/firey_flow.h"
#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/asperity/point_grid.h"
#include "lsgrain/error.h"
#include "lsgrain/generate/ballast_generator.h"
#include "lsgrain/io/input_file.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/levelset/widen_band.h"
#include "lsgrain/mesh/load_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <openvdb/tools/LevelSetSphere.h>

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A sphere as OpenVDB's own tool writes it (exact distances, band `halfWidth` voxels each side).
openvdb::FloatGrid::Ptr sphere(float halfWidth, float radius = 0.02f, float voxel = 0.0016f)
{
    openvdb::initialize();
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, openvdb::Vec3f(0.0f), voxel, halfWidth);
    g->setName("sphere");
    return g;
}

// The same sphere through a file, as a .vdb from another tool reaches lsgrain.
std::string writeSphereFile(const std::string& dir, const std::string& name, float halfWidth)
{
    const std::string path = dir + "/" + name;
    openvdb::io::File f(path);
    f.write(openvdb::GridPtrVec{sphere(halfWidth)});
    f.close();
    return path;
}

}  // namespace

TEST_CASE("widenBand keeps the old band and marches exact distances out to 5 voxels", "[widen_band]")
{
    const auto thin = sphere(3.0f), wide = sphere(5.0f);
    REQUIRE(lsgrain::bandHalfWidthVoxels(*thin) == Approx(3.0));
    const auto w = lsgrain::widenBand(*thin, 5.0);
    const double dx = thin->voxelSize()[0], r = 0.02;
    REQUIRE(w->background() == Approx(5.0 * dx).epsilon(1e-6));
    REQUIRE(w->getName() == "sphere");
    REQUIRE(w->getGridClass() == openvdb::GRID_LEVEL_SET);
    auto thinAcc = thin->getConstAccessor();
    double worst = 0.0;
    std::size_t kept = 0;
    for (auto it = w->cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        REQUIRE(std::abs(*it) < w->background());
        if (thinAcc.isValueOn(c)) {  // the old band, bit for bit
            REQUIRE(*it == thinAcc.getValue(c));
            ++kept;
            continue;
        }
        const double exact = thin->indexToWorld(c).length() - r;
        worst = std::max(worst, std::abs(*it - exact) / dx);
    }
    REQUIRE(kept == thin->activeVoxelCount());
    // Fast sweeping is first order: on a sphere of 12.5 voxels radius its error 2 voxels out
    // stays a small fraction of a voxel (measured 0.07); 0.25 voxel leaves room, and is far below
    // what would show in the flow (speeds are extended from the surface).
    REQUIRE(worst < 0.25);
    // The new band holds nearly the voxels createLevelSetSphere(half-width 5) makes active: those
    // near 5 voxels fall either side by the sweep's first-order error (measured 1.8 % fewer).
    REQUIRE(double(w->activeVoxelCount()) == Approx(double(wide->activeVoxelCount())).epsilon(0.03));
    REQUIRE_THROWS_AS(lsgrain::widenBand(*wide, 5.0), lsgrain::Error);
}

TEST_CASE("readLevelSets widens a 3-voxel band to the flow's 5, with one warning", "[widen_band]")
{
    const std::string dir = test::scratchDir("widen-read");
    const std::string path = writeSphereFile(dir, "thin.vdb", 3.0f);
    std::vector<std::string> warnings;
    const auto grids = lsgrain::readLevelSets(path, [&](const std::string& m) { warnings.push_back(m); });
    REQUIRE(grids.size() == 1);
    REQUIRE(lsgrain::bandHalfWidthVoxels(*grids[0]) == Approx(5.0));
    REQUIRE(warnings.size() == 1);
    REQUIRE_THAT(warnings[0], Contains("thin.vdb: grid 'sphere': narrow band of 3 voxels widened to 5"));
    // A band already wide enough is read as written, silently.
    warnings.clear();
    const auto five = lsgrain::readLevelSets(writeSphereFile(dir, "five.vdb", 5.0f), [&](const std::string& m) { warnings.push_back(m); });
    REQUIRE(warnings.empty());
    REQUIRE(five[0]->activeVoxelCount() == sphere(5.0f)->activeVoxelCount());
}

TEST_CASE("abrade a 3-voxel-band sphere from a .vdb: the same levels as the 5-voxel sphere", "[widen_band]")
{
    const std::string dir = test::scratchDir("widen-abrade");
    const std::string thin = writeSphereFile(dir, "thin.vdb", 3.0f), wide = writeSphereFile(dir, "wide.vdb", 5.0f);
    lsgrain::AbradeFilesOptions o;
    o.abrasion.levelsPct = {5.0, 20.0};
    std::vector<std::string> warnings;
    lsgrain::Callbacks cb;
    cb.warn = [&](const std::string& m) { warnings.push_back(m); };
    const auto a = lsgrain::abradeFiles({thin}, dir + "/out_thin", o, cb);
    REQUIRE(warnings.size() == 1);
    REQUIRE_THAT(warnings[0], Contains("widened to 5"));
    const auto b = lsgrain::abradeFiles({wide}, dir + "/out_wide", o);
    REQUIRE(a.rows.size() == 3);
    REQUIRE(b.rows.size() == 3);
    // The fresh particle: the mass integral reaches 2.5 voxels, inside the kept 3-voxel band, so
    // the two grids weigh the same to float rounding.
    REQUIRE(a.rows[0].shape.mass.mass == Approx(b.rows[0].shape.mass.mass).epsilon(1e-9));
    for (std::size_t k = 1; k < 3; ++k) {
        // Each level lands within the flow's tolerance (1e-4 of the mass) of its target, so two
        // runs differ by at most twice that.
        REQUIRE(std::abs(a.rows[k].massLossPct - b.rows[k].massLossPct) <= 2e-2);
        REQUIRE(std::abs(a.rows[k].shape.mass.mass - b.rows[k].shape.mass.mass) <= 2e-4 * b.rows[0].shape.mass.mass);
        // The flow itself: its time to reach the level differs only through the swept voxels
        // beyond 3 voxels, which the first redistancing replaces (measured 0.02 %; 0.5 % allows
        // for the step count differing by one).
        REQUIRE(a.rows[k].time == Approx(b.rows[k].time).epsilon(5e-3));
    }
}

TEST_CASE("FireyFlow names the remedy for a thin band, and refuses bad steps and targets", "[abrasion][args]")
{
    REQUIRE_THROWS_WITH(lsgrain::FireyFlow(*sphere(3.0f)), Contains("narrow band too thin") && Contains("widenBand"));
    lsgrain::FireyFlow flow(*sphere(5.0f));
    REQUIRE_THROWS_WITH(flow.step(-1.0), Contains("must be positive"));
    REQUIRE_THROWS_WITH(flow.step(std::numeric_limits<double>::quiet_NaN()), Contains("must be positive"));
    REQUIRE_THROWS_WITH(flow.step(0.0), Contains("must be positive"));
    REQUIRE(flow.time() == 0.0);
    REQUIRE(flow.steps() == 0);
    flow.advanceTo(0.02);
    REQUIRE_THROWS_WITH(flow.advanceTo(0.01), Contains("below the flow's present"));
    REQUIRE_THROWS_WITH(flow.advanceTo(0.05, std::numeric_limits<double>::quiet_NaN()), Contains("tolerance"));
    REQUIRE_THROWS_WITH(flow.advanceTo(0.05, -1e-4), Contains("tolerance"));
    REQUIRE(flow.massLoss() == Approx(0.02).margin(1e-4));
}

TEST_CASE("levelSetToMesh refuses an iso-value outside the band, NaN included", "[args]")
{
    const auto g = sphere(5.0f);
    REQUIRE_THROWS_WITH(lsgrain::levelSetToMesh(*g, std::numeric_limits<double>::quiet_NaN()), Contains("outside its narrow band"));
    REQUIRE_THROWS_WITH(lsgrain::levelSetToMesh(*g, 1e30), Contains("outside its narrow band"));
    REQUIRE_THROWS_WITH(lsgrain::levelSetToMesh(*g, 0.0, 2.0), Contains("adaptivity"));
    REQUIRE_FALSE(lsgrain::levelSetToMesh(*g, 0.5 * g->background()).empty());
}

TEST_CASE("APSS on coincident vertices is an error, not an endless search", "[apss][args]")
{
    lsgrain::Mesh m;
    m.vertices.assign(20, Eigen::Vector3d(0.1, 0.2, 0.3));
    for (int i = 0; i + 2 < 20; i += 3) m.triangles.push_back({i, i + 1, i + 2});
    REQUIRE_THROWS_WITH(lsgrain::apssCurvatures(m), Contains("20 vertices lie at one point"));
    m.triangles.clear();
    REQUIRE_THROWS_WITH(lsgrain::apssCurvatures(m), Contains("one point"));
    // Spread, but every vertex one of 16 at the same place: no vertex radius.
    lsgrain::Mesh d;
    for (int c = 0; c < 2; ++c)
        for (int k = 0; k < 16; ++k) d.vertices.emplace_back(double(c), 0.0, 0.0);
    REQUIRE_THROWS_WITH(lsgrain::apssCurvatures(d), Contains("others at the same point"));
    REQUIRE_THROWS_AS(lsgrain::PointGrid(d.vertices, 0.0), lsgrain::Error);
    // k beyond the point count: the farthest point, found in a bounded number of doublings.
    const lsgrain::PointGrid grid(d.vertices, 1e-3);
    REQUIRE(grid.kthSquaredDistance(Eigen::Vector3d::Zero(), 100) == Approx(1.0));
}

TEST_CASE("APSS polls the stop flag and reports progress", "[apss]")
{
    const lsgrain::Mesh m = test::icosphere(4);  // 2562 vertices: 11 blocks
    lsgrain::Callbacks cb;
    int polls = 0;
    cb.stop = [&] { return ++polls > 2; };
    REQUIRE_THROWS_AS(lsgrain::apssCurvatures(m, {}, cb), lsgrain::Interrupted);
    double last = 0, total = 0;
    lsgrain::Callbacks p;
    p.progress = [&](const lsgrain::Progress& q) { last = std::max(last, q.done), total = q.total; };
    const auto c = lsgrain::apssCurvatures(m, {}, p);
    REQUIRE(total == double(m.vertices.size()));
    REQUIRE(last == total);
    REQUIRE(c.k1.size() == m.vertices.size());
}

TEST_CASE("checkInputFile refuses what is not a regular, readable file", "[input_file]")
{
    const std::string dir = test::scratchDir("input-file");
    REQUIRE_THROWS_WITH(lsgrain::checkInputFile(dir + "/nowhere.stl"), Contains("nowhere.stl: no such file"));
    fs::create_directory(dir + "/folder.vdb");
    REQUIRE_THROWS_WITH(lsgrain::checkInputFile(dir + "/folder.vdb"), Contains("folder.vdb: is a folder"));
    REQUIRE_THROWS_WITH(lsgrain::checkInputFile("/dev/urandom"), Contains("/dev/urandom: is a device"));
    std::ofstream(dir + "/good.stl") << "solid x\nendsolid x\n";
    REQUIRE_NOTHROW(lsgrain::checkInputFile(dir + "/good.stl"));
    REQUIRE_THROWS_WITH(lsgrain::checkInputFile(dir + "/good.stl" + std::string(1, '\0') + "tail"), Contains("NUL byte"));
    // Every reader goes through it: meshes, VDB files.
    REQUIRE_THROWS_WITH(lsgrain::readMeshFile("/dev/urandom"), Contains("is a device"));
    REQUIRE_THROWS_WITH(lsgrain::readLevelSets(dir + "/folder.vdb"), Contains("folder.vdb: is a folder"));
    REQUIRE_THROWS_WITH(lsgrain::readLevelSets("/dev/null"), Contains("/dev/null: is a device"));
    std::string nul = dir + "/good.stl";
    nul += '\0';
    REQUIRE_THROWS_WITH(lsgrain::loadMesh(nul), Contains("NUL byte"));
}

TEST_CASE("an OBJ of comments only holds no faces", "[mesh_io]")
{
    const std::string path = test::scratchDir("obj-comments") + "/comments.obj";
    std::ofstream(path) << "# exported by nothing\n# no vertices, no faces\n";
    REQUIRE_THROWS_WITH(lsgrain::readMeshFile(path), Contains("comments.obj: file holds no faces"));
}

TEST_CASE("generateBallast refuses diameters that are not particle sizes", "[generator][args]")
{
    lsgrain::BallastOptions o;
    o.count = 1;
    o.dMax = 1e9;  // 1e12 mm
    REQUIRE_THROWS_WITH(lsgrain::generateBallast(o), Contains("not particle sizes"));
    o.dMax = 0.063, o.dMin = 1e-9;
    REQUIRE_THROWS_WITH(lsgrain::generateBallast(o), Contains("not particle sizes"));
}
