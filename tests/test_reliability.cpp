// Reliability regressions in the library: voxel-size range, level names, level-set checks on read,
// staging folders (all or nothing, merged or replacing), numeric CSV tables, grids by name,
// clean-mesh option checks, the sampler's accessor lifetime.
#include "support.h"

#include "lsgrain/abrasion/abrade_files.h"
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/io/csv_columns.h"
#include "lsgrain/io/staging_folder.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/levelset/check_level_set.h"
#include "lsgrain/levelset/from_mesh.h"
#include "lsgrain/levelset/grid_mass.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/particle.h"
#include "lsgrain/shape/measure_level_set.h"

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

/// Icosphere of equivalent diameter `deq` (m), as loadMesh would return it.
lsgrain::LoadedMesh sphereOfDiameter(double deq, const std::string& name)
{
    const lsgrain::Mesh unit = test::icosphere(4);
    const double v = test::polyhedral(unit).volume;
    const double s = deq / std::cbrt(6.0 * v / M_PI);
    return test::asLoaded(test::scaled(unit, {s, s, s}), name);
}

fs::path scratch(const std::string& name) { return test::scratchDir("reliability-" + name); }

std::size_t entries(const fs::path& dir)
{
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST_CASE("voxels below OpenVDB's smallest scale are refused with the file named", "[reliability]")
{
    // 0.62 mm at N = 50: 12.4 um voxels, which OpenVDB's transform cannot hold (was an
    // ArithmeticError, exit 2).
    const auto small = sphereOfDiameter(0.62e-3, "grain.stl");
    REQUIRE_THROWS_WITH(lsgrain::makeParticle(small, {}), Contains("grain.stl") && Contains("voxel size") &&
                                                             Contains("below the smallest"));
    REQUIRE_THROWS_AS(lsgrain::levelSetFromMesh(small.mesh, 1e-6, 5.0), lsgrain::Error);
    REQUIRE_THROWS_AS(lsgrain::levelSetFromMesh(small.mesh, 1e3, 5.0), lsgrain::Error);
    REQUIRE_THROWS_AS(lsgrain::validateVoxelSize(std::nan(""), "x"), lsgrain::Error);
}

TEST_CASE("the smallest supported voxel gives a correct particle", "[reliability]")
{
    // D_eq 1 mm at N = 50: voxel 20 um, just above kMinVoxelSize. The Appendix volume must match
    // the icosphere's exact volume as it does at ballast size: 1 % covers the N = 50 bias seen in
    // test_mass_properties at any scale (the computation is scale-free in voxels).
    const auto grain = sphereOfDiameter(1.0e-3, "grain.stl");
    const auto grid = lsgrain::makeParticle(grain, {});
    REQUIRE(grid->voxelSize()[0] == Approx(2.0e-5).epsilon(1e-9));
    const double exact = test::polyhedral(grain.mesh).volume;
    CHECK(lsgrain::massProperties(*grid, 2700.0).volume == Approx(exact).epsilon(0.01));
}

TEST_CASE("level names must differ at their printed precision", "[reliability][abrasion]")
{
    REQUIRE_NOTHROW(lsgrain::validateLevels({2.5, 5, 10, 20, 30}));
    REQUIRE_NOTHROW(lsgrain::validateLevels({0.1, 0.2}));
    REQUIRE_THROWS_WITH(lsgrain::validateLevels({5, 5.01}), Contains("both named A05.0"));
    REQUIRE_THROWS_WITH(lsgrain::validateLevels({0.01}), Contains("like the fresh particle"));
    REQUIRE_THROWS_WITH(lsgrain::validateLevels({5, 4}), Contains("increase strictly"));
    REQUIRE_THROWS_AS(lsgrain::validateLevels({std::nan("")}), lsgrain::Error);
}

TEST_CASE("a stray-shell fraction outside 0 to below 1 is refused", "[reliability][mesh]")
{
    lsgrain::CleanOptions o;
    for (double f : {-1.0, 1.0, 2.0, std::nan("")}) {
        o.strayShellFraction = f;
        REQUIRE_THROWS_WITH(lsgrain::validate(o), Contains("stray-shell fraction"));
    }
    o.strayShellFraction = 0.0;
    REQUIRE_NOTHROW(lsgrain::validate(o));
}

TEST_CASE("level sets read from outside are checked: NaN, voxel size, sign", "[reliability][io]")
{
    const fs::path dir = scratch("vdb");
    const auto good = lsgrain::makeParticle(sphereOfDiameter(0.03, "s.stl"), {});
    REQUIRE_NOTHROW(lsgrain::checkLevelSet(*good, "good"));

    auto nanGrid = good->deepCopy();
    nanGrid->tree().setValueOn(nanGrid->tree().cbeginValueOn().getCoord(), std::nanf(""));
    lsgrain::writeVdb((dir / "nan.vdb").string(), {nanGrid});
    REQUIRE_THROWS_WITH(lsgrain::readLevelSets((dir / "nan.vdb").string()), Contains("nan.vdb") && Contains("non-finite"));

    // A sign-flipped grid (inside positive): background -halfWidth*dx.
    auto flipped = good->deepCopy();
    for (auto it = flipped->tree().beginValueAll(); it; ++it) it.setValue(-*it);
    flipped->tree().root().setBackground(-good->background(), false);
    lsgrain::writeVdb((dir / "flipped.vdb").string(), {flipped});
    REQUIRE_THROWS_WITH(lsgrain::readLevelSets((dir / "flipped.vdb").string()), Contains("flipped.vdb") && Contains("inside-out"));

    auto huge = good->deepCopy();
    huge->setTransform(openvdb::math::Transform::createLinearTransform(1000.0));
    lsgrain::writeVdb((dir / "huge.vdb").string(), {huge});
    REQUIRE_THROWS_WITH(lsgrain::readLevelSets((dir / "huge.vdb").string()), Contains("huge.vdb") && Contains("voxel size 1000 m"));

    lsgrain::writeVdb((dir / "good.vdb").string(), {good});
    REQUIRE(lsgrain::readLevelSets((dir / "good.vdb").string()).size() == 1);
}

TEST_CASE("a staging folder leaves nothing unless committed, and merges folders", "[reliability][io]")
{
    const fs::path dir = scratch("staging");
    {
        lsgrain::StagingFolder s(dir.string());
        std::ofstream(s.file("a.txt")) << "a";
        REQUIRE(entries(dir) == 1);  // only the hidden staging folder
    }
    REQUIRE(entries(dir) == 0);
    {
        lsgrain::StagingFolder s((dir / "new" / "deeper").string());  // a folder it creates is removed again
    }
    REQUIRE(!fs::exists(dir / "new"));
    fs::create_directories(dir / "meshes");
    std::ofstream(dir / "meshes" / "old.ply") << "old";
    {
        lsgrain::StagingFolder s(dir.string());
        fs::create_directories(s.file("meshes"));
        std::ofstream(s.file("meshes/new.ply")) << "new";
        std::ofstream(s.file("table.csv")) << "t";
        s.commit();
    }
    REQUIRE(fs::exists(dir / "meshes" / "old.ply"));
    REQUIRE(fs::exists(dir / "meshes" / "new.ply"));
    REQUIRE(fs::exists(dir / "table.csv"));
    REQUIRE(entries(dir) == 2);

    std::ofstream(dir / "afile") << "x";
    REQUIRE_THROWS_WITH(lsgrain::StagingFolder((dir / "afile").string()), Contains("afile: exists and is not a folder"));
    REQUIRE_THROWS_WITH(lsgrain::checkOutputFile((dir / "nowhere" / "x.csv").string()), Contains("does not exist"));
    REQUIRE_THROWS_WITH(lsgrain::checkOutputFile(dir.string()), Contains("is a folder"));
}

TEST_CASE("a staging folder committed in place of its folder leaves only the staged files", "[reliability][io]")
{
    const fs::path dir = scratch("staging-replace");
    fs::create_directories(dir / "old" / "sub");
    std::ofstream(dir / "old" / "sub" / "stale.vtp") << "stale";
    std::ofstream(dir / "kept.csv") << "old";
    {
        lsgrain::StagingFolder s(dir.string());
        std::ofstream(s.file("kept.csv")) << "new";
        std::ofstream(s.file("fresh.json")) << "{}";
        s.commitReplacing();
    }
    CHECK(entries(dir) == 2);  // kept.csv, fresh.json: neither the stale folder nor the staging folder
    std::ifstream f(dir / "kept.csv");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK(text == "new");
    CHECK(fs::exists(dir / "fresh.json"));
}

TEST_CASE("a numeric CSV table is read by column; a bad field names the file and row", "[reliability][io]")
{
    const fs::path dir = scratch("csv");
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const lsgrain::CsvColumns t = lsgrain::readCsvColumns(write("ok.csv", "step,eps1\n0,0\n\n100,1.5e-3\n"));
    REQUIRE(t.names == std::vector<std::string>{"step", "eps1"});
    CHECK(t.at("step") == std::vector<double>{0, 100});
    CHECK(t.at("eps1") == std::vector<double>{0, 1.5e-3});  // strtod of the printed text: exact
    CHECK(t.find("q_Pa") == nullptr);
    CHECK_THROWS_WITH(t.at("q_Pa"), Contains("ok.csv: lacks the column q_Pa"));
    CHECK_THROWS_WITH(lsgrain::readCsvColumns(write("word.csv", "a,b\n1,2\n3,x\n")), Contains("word.csv:3: 'x' is not a number"));
    CHECK_THROWS_WITH(lsgrain::readCsvColumns(write("long.csv", "a,b\n1,2,3\n")), Contains("long.csv:2: more fields than the header"));
    CHECK_THROWS_WITH(lsgrain::readCsvColumns(write("short.csv", "a,b\n1\n")), Contains("short.csv:2: fewer fields than the header"));
    CHECK_THROWS_WITH(lsgrain::readCsvColumns(write("empty.csv", "")), Contains("empty.csv: empty"));
    CHECK_THROWS_WITH(lsgrain::readCsvColumns((dir / "none.csv").string()), Contains("none.csv: cannot read"));
}

TEST_CASE("a level set is found by name, the first one when no name is given", "[reliability][io]")
{
    const fs::path dir = scratch("by-name");
    lsgrain::ParticleOptions po;
    po.resolution = 16;
    auto a = lsgrain::makeParticle(sphereOfDiameter(0.05, "a.stl"), po, "A00.0");
    auto b = lsgrain::makeParticle(sphereOfDiameter(0.04, "b.stl"), po, "A10.0");
    const std::string path = (dir / "two.vdb").string();
    lsgrain::writeVdb(path, {a, b});
    CHECK(lsgrain::readLevelSet(path, "A10.0")->getName() == "A10.0");
    CHECK(lsgrain::readLevelSet(path, "")->getName() == "A00.0");
    CHECK_THROWS_WITH(lsgrain::readLevelSet(path, "A20.0"), Contains("two.vdb: no level-set grid named 'A20.0'"));
}

TEST_CASE("measuring twice gives identical alpha_p (normals sample a live accessor)", "[reliability][shape]")
{
    // The sampler once held a destroyed temporary accessor (stack-use-after-scope): the sanitizer
    // job (scripts/sanitize.sh) runs this test and fails on it. Here: two measurements with other
    // work between them agree exactly, and a sphere's alpha_p is near 0 (0.3 deg is the faceting
    // floor documented in measure.cpp).
    const auto grid = lsgrain::makeParticle(sphereOfDiameter(0.03, "s.stl"), {});
    const auto a = lsgrain::measureLevelSet(*grid, 2700.0);
    const auto other = lsgrain::makeParticle(sphereOfDiameter(0.02, "t.stl"), {});
    const auto b = lsgrain::measureLevelSet(*grid, 2700.0);
    REQUIRE(a.indices.alphaPDeg == b.indices.alphaPDeg);
    CHECK(a.indices.alphaPDeg < 1.0);
    CHECK(other->activeVoxelCount() > 0);
}

TEST_CASE("a voxel size option gives every particle exactly that voxel", "[reliability]")
{
    // Was: D_eq/h rounded to an integer resolution per particle, so voxels differed from h.
    lsgrain::ParticleOptions o;
    o.voxelSize = 4.1e-4;
    for (double deq : {0.021, 0.0337, 0.05}) {
        const auto g = lsgrain::makeParticle(sphereOfDiameter(deq, "s.stl"), o);
        CHECK(g->voxelSize()[0] == o.voxelSize);
    }
    o.voxelSize = -1.0;
    REQUIRE_THROWS_AS(lsgrain::validate(o), lsgrain::Error);
}

TEST_CASE("a stop in the middle of a parallel batch ends every input cleanly: Interrupted, nothing written", "[reliability][abrasion]")
{
    // The stop's exception must not cross TBB's loop: it cancelled the other inputs' nested
    // algorithms half done (a broken tree, then a segfault in its mass integral; seen from Python).
    const fs::path d = scratch("stop-batch");
    std::vector<std::string> in;
    for (int k = 0; k < 4; ++k) {
        in.push_back((d / ("s" + std::to_string(k) + ".stl")).string());
        lsgrain::saveMesh(sphereOfDiameter(0.04 + 0.002 * k, "s").mesh, in.back());
    }
    lsgrain::AbradeFilesOptions o;
    o.abrasion.levelsPct = {5, 10, 20};
    o.particle.resolution = 24;
    for (int round = 0; round < 6; ++round) {  // stops at different points of the work
        std::atomic<int> calls{0};
        lsgrain::Callbacks cb;
        cb.progress = [&](const lsgrain::Progress&) { ++calls; };
        cb.stop = [&, after = 15 + 40 * round] { return calls.load() > after; };
        const fs::path out = d / ("out" + std::to_string(round));
        CHECK_THROWS_AS(lsgrain::abradeFiles(in, out.string(), o, cb), lsgrain::Interrupted);
        CHECK_FALSE(fs::exists(out));
    }
}
