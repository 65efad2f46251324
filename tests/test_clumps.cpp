// Sphere clumps of level sets: a sphere, an ellipsoid (analytic containment), the errors in
// clumps.csv against a recomputation in this file, determinism, bad options.
#include "support.h"

#include "lsgrain/clumps/clump_level_set.h"
#include "lsgrain/clumps/export_clumps.h"
#include "lsgrain/clumps/sphere_clump.h"
#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/levelset/to_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <openvdb/tools/LevelSetSphere.h>
#include <sstream>
#include <tbb/task_arena.h>

namespace fs = std::filesystem;

namespace {

const Eigen::Vector3d kAxes(0.03, 0.02, 0.012);  // m: an elongated, flat ellipsoid

openvdb::FloatGrid::Ptr ellipsoid()
{
    static openvdb::FloatGrid::Ptr grid = [] {
        lsgrain::ParticleOptions o;
        o.resolution = 40;
        return lsgrain::makeParticle(test::asLoaded(test::scaled(test::icosphere(5), kAxes), "ellipsoid"), o);
    }();
    return grid;
}

lsgrain::ClumpOptions volumeRule(double e)
{
    lsgrain::ClumpOptions o;
    o.volumeError = e;
    return o;
}

std::vector<std::map<std::string, std::string>> readCsv(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::map<std::string, std::string> row;
        std::size_t n = 0;
        for (std::string f; std::getline(ls, f, ',');) row[header.at(n++)] = f;
        rows.push_back(row);
    }
    return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

}  // namespace

TEST_CASE("a sphere's clump is one sphere of its radius", "[clumps]")
{
    openvdb::initialize();
    const double R = 0.02, h = R / 25;  // N = 50; centre on a voxel centre (the candidates' lattice)
    const auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(float(R), openvdb::Vec3f(0, 0, 0), float(h), 5.0f);
    for (double e : {0.05, 0.01}) {
        const lsgrain::Clump c = lsgrain::sphereClump(*grid, volumeRule(e));
        REQUIRE(c.spheres.size() == 1);
        CHECK(c.stopRule == "volume-error");
        // meshToVolume's distance to the iso-surface's chords: inside by << 0.1 voxel at R = 25 voxels.
        CHECK(c.spheres[0].radius == Approx(R).margin(0.1 * h));
        CHECK(c.spheres[0].centre.norm() < 1e-9);
    }
}

TEST_CASE("an ellipsoid's clump meets the volume error asked for; its inertia converges", "[clumps]")
{
    const auto grid = ellipsoid();
    const double h = grid->voxelSize()[0];
    double lastInertia = 1.0;
    std::size_t lastCount = 0;
    for (double e : {0.10, 0.05, 0.02, 0.01}) {
        const lsgrain::Clump c = lsgrain::sphereClump(*grid, volumeRule(e));
        const auto cg = lsgrain::clumpLevelSet(c.spheres, grid->transform(), 5.0, "clump");
        const lsgrain::MassProperties g = lsgrain::massProperties(*grid, 1.0), m = lsgrain::massProperties(*cg, 1.0);
        INFO("tolerance " << e << ": " << c.spheres.size() << " spheres, stop " << c.stopRule);
        CHECK(c.stopRule == "volume-error");
        // The placement's running sum and this recount differ by the weight table's 1e-6 per voxel.
        CHECK(std::abs(m.volume / g.volume - 1.0) <= e + 1e-5);
        double inertia = 0;
        for (int a = 0; a < 3; ++a) inertia = std::max(inertia, std::abs(m.principalMoments[a] / g.principalMoments[a] - 1.0));
        CHECK(inertia < lastInertia);  // a tighter volume tolerance brings every principal moment closer
        CHECK(c.spheres.size() > lastCount);
        lastInertia = inertia;
        lastCount = c.spheres.size();
        // Every sphere inside the ellipsoid within half a voxel: points on the sphere shrunk by h/2
        // satisfy the ellipsoid's equation (the grain is the inscribed icosphere, inside it).
        int outside = 0;
        for (const auto& s : c.spheres)
            for (int k = 0; k < 200; ++k) {
                const double z = 1.0 - (k + 0.5) / 100.0, rho = std::sqrt(1.0 - z * z), t = 2.399963 * k;
                const Eigen::Vector3d p = s.centre + (s.radius - 0.5 * h) * Eigen::Vector3d(rho * std::cos(t), rho * std::sin(t), z);
                if (p.cwiseQuotient(kAxes).squaredNorm() > 1.0) ++outside;
            }
        CHECK(outside == 0);
    }
    // At 1 % volume error the moments are within a few per cent (the extremities, which weigh most
    // in the moments, are the last to be filled).
    CHECK(lastInertia < 0.05);
}

TEST_CASE("the inertia and surface rules stop where they say", "[clumps]")
{
    const auto grid = ellipsoid();
    const double h = grid->voxelSize()[0];
    lsgrain::ClumpOptions o;
    o.inertiaError = 0.05;
    lsgrain::Clump c = lsgrain::sphereClump(*grid, o);
    REQUIRE(c.stopRule == "inertia-error");
    auto cg = lsgrain::clumpLevelSet(c.spheres, grid->transform(), 5.0, "clump");
    const lsgrain::MassProperties g = lsgrain::massProperties(*grid, 1.0), m = lsgrain::massProperties(*cg, 1.0);
    for (int a = 0; a < 3; ++a) CHECK(std::abs(m.principalMoments[a] / g.principalMoments[a] - 1.0) <= 0.05 + 1e-5);
    o = {};
    o.surfaceError = 3 * h;
    c = lsgrain::sphereClump(*grid, o);
    REQUIRE(c.stopRule == "surface-error");
    double gap = 0;  // the grain's iso-surface vertices' distance to the union, recounted
    for (const auto& v : lsgrain::levelSetToMesh(*grid).vertices) {
        double d = 1e300;
        for (const auto& s : c.spheres) d = std::min(d, (v - s.centre).norm() - s.radius);
        gap = std::max(gap, d);
    }
    CHECK(gap <= 3 * h);
    o = {};
    o.maxSpheres = 3;
    CHECK(lsgrain::sphereClump(*grid, o).spheres.size() == 3);
    CHECK(lsgrain::sphereClump(*grid, o).stopRule == "max-spheres");
}

TEST_CASE("clumps.csv holds the errors a recomputation from its sphere file gives", "[clumps]")
{
    const std::string dir = test::scratchDir("clumps_csv");
    const std::string vdb = dir + "/ellipsoid.vdb", out = dir + "/out";
    lsgrain::writeVdb(vdb, {ellipsoid()->deepCopy()});
    lsgrain::ExportClumpsOptions o;
    o.clump.volumeError = 0.03;
    o.gridFrame = true;  // the spheres on the grain's lattice: the recount's level set is the same grid
    o.formats = {"csv"};
    lsgrain::exportClumps({vdb}, out, o);
    const auto rows = readCsv(out + "/clumps.csv");
    REQUIRE(rows.size() == 1);
    const auto& row = rows[0];
    std::vector<lsgrain::ClumpSphere> spheres;
    for (const auto& s : readCsv(out + "/ellipsoid_spheres.csv"))
        spheres.push_back({Eigen::Vector3d(num(s, "x_m"), num(s, "y_m"), num(s, "z_m")), num(s, "r_m")});
    REQUIRE(spheres.size() == std::size_t(num(row, "spheres")));
    // The union on the grain's lattice, built here voxel by voxel (not with clumpLevelSet).
    const auto grain = ellipsoid();
    const double h = grain->voxelSize()[0], bg = grain->background();
    auto cg = openvdb::FloatGrid::create(float(bg));
    cg->setTransform(grain->transform().copy());
    cg->setGridClass(openvdb::GRID_LEVEL_SET);
    openvdb::CoordBBox box = grain->evalActiveVoxelBoundingBox();
    auto acc = cg->getAccessor();
    for (auto it = box.begin(); it; ++it) {
        const openvdb::Vec3d p = grain->indexToWorld(*it);
        double d = 1e300;
        for (const auto& s : spheres) d = std::min(d, (Eigen::Vector3d(p[0], p[1], p[2]) - s.centre).norm() - s.radius);
        if (d < bg) acc.setValue(*it, float(std::max(d, -bg)));
    }
    const lsgrain::ShapeRecord g = lsgrain::measureLevelSet(*grain, o.particle.density), c = lsgrain::measureLevelSet(*cg, o.particle.density);
    // %.9g in the file; the CSV's sphere coordinates (9 digits) move phi by < 1e-9 m.
    CHECK(num(row, "volume_grain_m3") == Approx(g.mass.volume).epsilon(1e-7));
    CHECK(num(row, "volume_clump_m3") == Approx(c.mass.volume).epsilon(1e-6));
    CHECK(num(row, "volume_error") == Approx(c.mass.volume / g.mass.volume - 1.0).margin(1e-6));
    CHECK(std::abs(num(row, "volume_error")) <= 0.03 + 1e-5);
    for (int a = 0; a < 3; ++a) {
        CHECK(num(row, "I" + std::to_string(a + 1) + "_clump_kg_m2") == Approx(c.mass.principalMoments[a]).epsilon(1e-6));
        CHECK(num(row, "I" + std::to_string(a + 1) + "_grain_kg_m2") == Approx(g.mass.principalMoments[a]).epsilon(1e-7));
    }
    CHECK(num(row, "alpha_p_clump_deg") == Approx(c.indices.alphaPDeg).margin(1e-4));
    CHECK(num(row, "alpha_p_error_deg") == Approx(c.indices.alphaPDeg - g.indices.alphaPDeg).margin(1e-4));
    double gap = 0;
    for (const auto& v : lsgrain::levelSetToMesh(*grain).vertices) {
        double d = 1e300;
        for (const auto& s : spheres) d = std::min(d, (v - s.centre).norm() - s.radius);
        gap = std::max(gap, d);
    }
    CHECK(num(row, "surface_error_m") == Approx(gap).margin(1e-8));
    (void)h;
}

TEST_CASE("clumps are the same for 1 and 2 threads", "[clumps]")
{
    const auto grid = ellipsoid();
    const auto run = [&](int threads) {
        tbb::task_arena arena(threads);
        lsgrain::Clump c;
        arena.execute([&] { c = lsgrain::sphereClump(*grid, volumeRule(0.02)); });
        return c;
    };
    const lsgrain::Clump a = run(1), b = run(2);
    REQUIRE(a.spheres.size() == b.spheres.size());
    for (std::size_t n = 0; n < a.spheres.size(); ++n) {
        CHECK(a.spheres[n].centre == b.spheres[n].centre);
        CHECK(a.spheres[n].radius == b.spheres[n].radius);
    }
}

TEST_CASE("bad clump options and inputs are refused before any output", "[clumps]")
{
    lsgrain::ClumpOptions o;
    o.maxSpheres = 0;
    CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("--max-spheres 0"));
    for (double e : {-0.1, 1.0, 1.5}) {
        o = {};
        o.volumeError = e;
        CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("--volume-error"));
        o = {};
        o.inertiaError = e;
        CHECK_THROWS_WITH(lsgrain::validate(o), Catch::Contains("--inertia-error"));
    }
    CHECK_THROWS_WITH(lsgrain::validateClumpFormats({"csv", "stl"}), Catch::Contains("unknown format 'stl'"));
    // A fog volume is not a level set: refused naming the file, nothing written.
    const std::string dir = test::scratchDir("clumps_bad");
    auto fog = openvdb::FloatGrid::create(0.0f);
    fog->setGridClass(openvdb::GRID_FOG_VOLUME);
    fog->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
    lsgrain::writeVdb(dir + "/fog.vdb", {fog});
    CHECK_THROWS_WITH(lsgrain::exportClumps({dir + "/fog.vdb"}, dir + "/out", {}), Catch::Contains("fog.vdb"));
    CHECK_FALSE(fs::exists(dir + "/out"));
}
