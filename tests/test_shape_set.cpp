// Shape-set files (triaxial/shape_set.h, `[shapes] set`): each listed shape gets its own scale
// (the volume of a shape scaled by s is s^3 times, against the same file loaded with shapes.scale =
// s); a triaxial run and a study take the set; a missing stone, a zero scale, a bad header or an
// empty set are one error naming the set file and line, before any folder is made.
#include "support.h"

#include "lsgrain/dem/shape_library.h"
#include "lsgrain/generate/ballast_generator.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/study/level_table.h"
#include "lsgrain/study/triaxial_study.h"
#include "lsgrain/triaxial/effective_config.h"
#include "lsgrain/triaxial/shape_set.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace lsgrain;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

/// Two generated shapes in d/stones (metres) and a config naming `set`.
fs::path setConfig(const fs::path& d, const std::string& set, const std::string& extra = "", const std::string& tail = "")
{
    fs::create_directories(d / "stones");
    if (!fs::exists(d / "stones" / "s1.stl")) {
        BallastOptions g;
        g.count = 2, g.seed = 7;
        int k = 0;
        for (const auto& p : generateBallast(g)) saveMesh(p.mesh, (d / "stones" / ("s" + std::to_string(k++) + ".stl")).string());
    }
    std::ofstream(d / "set.csv") << set;
    std::ofstream f(d / "c.toml");
    f << "[shapes]\nset = \"set.csv\"\ncopies = 4\nnodes = 300\nresolution = 20\n" << extra
      << "[contact]\nmode = \"deepest\"\nkn = 4e6\nks = 4e6\nrestitution = 0.5\nfriction = 0.5\n"
         "[specimen]\nsolid_fraction = 0.04\nseed = 1\n"
         "[isotropic]\nstress = 1e5\ntolerance = 0.02\nkinetic_ratio = 1e-8\nmax_steps = 400000\n"
         "[shear]\nstrain_rate = 0.2\naxial_strain = 0.45\n[servo]\nalpha = 0.05\nmax_speed = 0.2\n"
         "[integration]\ntime_step_factor = 0.2\nlocal_damping = 0.3\ndensity_scaling = 100.0\n"
         "[output]\nevery = 500\ncheckpoint_every = 2000\ncontacts_every = 2000\n"
      << tail;
    return d / "c.toml";
}

const char* kSet = "# two stones, the second twice as large\nfile,scale,note\nstones/s0.stl,1,as made\n\nstones/s1.stl, 2 ,doubled\n";

}  // namespace

TEST_CASE("shape set: each shape its own scale, in a run and a study", "[triaxial][config]")
{
    const fs::path d = test::scratchDir("shape-set");
    const fs::path cfg = setConfig(d, kSet);
    const ShapeSet set = readShapeSet((d / "set.csv").string());
    REQUIRE(set.files.size() == 2);
    CHECK(set.files[1] == (d / "stones" / "s1.stl").lexically_normal().string());
    CHECK(set.scales == std::vector<double>{1.0, 2.0});

    // Per-file scales against the same files loaded with one scale each (the existing path).
    ShapeLibraryOptions o;
    o.nodes = 300, o.resolution = 20, o.scales = set.scales;
    const auto lib = loadShapeLibrary(set.files, o);
    ShapeLibraryOptions one = o;
    one.scales.clear(), one.scale = 2;
    const auto doubled = loadShapeLibrary({set.files[1]}, one);
    CHECK(lib[1]->volume() == doubled[0]->volume());  // the same arithmetic: bit for bit
    one.scale = 1;
    const auto plain = loadShapeLibrary({set.files[1]}, one);
    CHECK(lib[1]->volume() == Approx(8 * plain[0]->volume()).epsilon(1e-6));  // s^3; the float grid's rounding

    const TriaxialConfig c = readTriaxialConfig(cfg.string());
    CHECK(c.files == set.files);
    CHECK(c.fileScales == set.scales);
    const std::string eff = effectiveConfigToml(c);
    CHECK_THAT(eff, Contains("set = \"" + (d / "set.csv").lexically_normal().string() + "\""));
    // The effective config reads back to the same shapes.
    std::ofstream(d / "eff.toml") << eff;
    const TriaxialConfig back = readTriaxialConfig((d / "eff.toml").string());
    CHECK(back.files == c.files);
    CHECK(back.fileScales == c.fileScales);

    // A run: its specimen holds the doubled shape (D50 of 8 + 8 bodies is the larger one's or between).
    TriaxialConfig rc = c;
    rc.axialStrain = 0.001, rc.outputEvery = 500;
    TriaxialRun run(rc, (d / "run").string(), false);
    run.run();
    const auto s = nlohmann::json::parse(test::readFile((d / "run" / "summary.json").string()));
    CHECK(s["particles"] == 8);
    // A study abrades the set's meshes and scales each level's grids by their stone's factor:
    // D_max is the largest I x scale, recomputed here shape by shape.
    const auto sc = readTriaxialStudyConfig(setConfig(d, kSet, "", "[study]\nlevels = [0, 20]\n").string());
    const auto r = runTriaxialStudy(sc, (d / "study").string(), false);
    REQUIRE(r.rows.size() == 2);
    for (const auto& row : r.rows) {
        const double level = row[0].second;
        const std::string grid = level == 0 ? "A00.0" : "A20.0";
        double dMax = 0;
        for (int k = 0; k < 2; ++k)
            dMax = std::max(dMax, shapeSetStats({(d / "study" / "abrasion" / ("s" + std::to_string(k) + ".vdb")).string()}, grid, 2700).dMax * set.scales[std::size_t(k)]);
        double got = -1;
        for (const auto& [key, v] : row)
            if (key == "D_max_m") got = v;
        CHECK(got == Approx(dMax).epsilon(1e-12));
    }
    // Each level's effective config names the study's set of abraded grids, which reads back with the stones' scales.
    const TriaxialConfig level = readTriaxialConfig((d / "study" / "A20.0" / "effective_config.toml").string());
    CHECK(level.shapeSet == (d / "study" / "shape_set.csv").lexically_normal().string());
    CHECK(level.fileScales == set.scales);
    CHECK(level.grid == "A20.0");
    CHECK(fs::path(level.files[1]).filename() == "s1.vdb");
}

TEST_CASE("shape set: a missing stone, a zero scale or a bad set is one error, nothing written", "[triaxial][config]")
{
    const fs::path d = test::scratchDir("shape-set-bad");
    auto refused = [&](const std::string& set, const std::string& message, const std::string& extra = "") {
        const fs::path cfg = setConfig(d, set, extra);
        INFO(set << extra);
        REQUIRE_THROWS_WITH(readTriaxialConfig(cfg.string()), Contains(message));
        CHECK(!fs::exists(d / "run"));
    };
    refused("file,scale\nstones/s0.stl,1\nstones/nope.obj,1\n", "set.csv: line 3: ");
    refused("file,scale\nstones/s0.stl,1\nstones/nope.obj,1\n", "nope.obj: no such shape file");
    refused("file,scale\nstones/s0.stl,0\n", "set.csv: line 2: scale '0' of stones/s0.stl must be a positive number");
    refused("file,scale\nstones/s0.stl,-1\n", "scale '-1'");
    refused("file,scale\nstones/s0.stl,big\n", "scale 'big'");
    refused("file,scale\nstones/s0.stl,nan\n", "scale 'nan'");
    refused("name,size\nstones/s0.stl,1\n", "set.csv: line 1: the header must name the columns file and scale");
    refused("# nothing\n", "set.csv: an empty shape set");
    refused("file,scale\n", "set.csv: the shape set lists no shapes");
    refused("file,scale\nstones/s0.stl\n", "set.csv: line 2: fewer columns than the header");
    refused(kSet, "c.toml: shapes.files: give shapes.set or shapes.files, not both", "files = [\"stones\"]\n");
    refused(kSet, "c.toml: shapes.scale: shapes.set gives each shape its own scale", "scale = 2\n");
    const fs::path cfg = setConfig(d, kSet);
    fs::remove(d / "set.csv");
    REQUIRE_THROWS_WITH(readTriaxialConfig(cfg.string()), Contains("set.csv: cannot read the shape set"));
}
