// The triaxial protocol in a periodic cell ([boundary] kind = "periodic", docs/triaxial.md): the
// end of compression on every axis from Eq. 7 over the cell, the shear's axes, image branches in
// contacts/, thread independence, and the configs it refuses.
#include "dem_support.h"
#include "support.h"
#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/micro/contact_snapshot.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tbb/global_control.h>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

/// 27 level-set spheres of radius 10 mm in a periodic cell: frictionless compression to 100 kPa,
/// then 2 % of shear (the walled sphereConfig of test_triaxial.cpp without its walls).
TriaxialConfig periodicSpheres(const fs::path& dir)
{
    auto g = test::sphereGrid(0.01, 10);
    g->setName("sphere");
    writeVdb((dir / "sphere.vdb").string(), {g});
    TriaxialConfig c;
    c.files = {(dir / "sphere.vdb").string()};
    c.copies = 27, c.nodes = 500, c.density = 2700 * 100.0;
    c.law.mode = LinearLawParams::Mode::deepest;
    c.law.restitution = 0.5;
    c.boundary = TriaxialBoundary::Periodic;
    c.solidFraction = 0.15, c.stressTolerance = 0.01, c.kineticRatio = 1e-8;
    c.strainRate = 0.02, c.axialStrain = 0.02;
    c.servoMaxSpeed = 0.2, c.localDamping = 0.3;
    c.outputEvery = 200, c.checkpointEvery = 1000, c.contactsEvery = 2000;
    return c;
}

std::vector<std::map<std::string, double>> rows(const fs::path& csv)
{
    std::istringstream in(test::readFile(csv.string()));
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> names;
    std::istringstream h(header);
    for (std::string n; std::getline(h, n, ',');) names.push_back(n);
    std::vector<std::map<std::string, double>> out;
    while (std::getline(in, line)) {
        std::istringstream r(line);
        auto& row = out.emplace_back();
        std::string v;
        for (std::size_t k = 0; k < names.size() && std::getline(r, v, ','); ++k) row[names[k]] = std::stod(v);
    }
    return out;
}

}  // namespace

TEST_CASE("periodic triaxial on spheres: every axis at sigma_0 from Eq. 7 over the cell, then shear at the configured rate", "[triaxial][periodic]")
{
    const fs::path d = test::scratchDir("triaxial-periodic");
    const TriaxialConfig c = periodicSpheres(d);
    std::string bytes1;
    for (const int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        const fs::path run = d / ("run" + std::to_string(threads));
        TriaxialRun r(c, run.string(), false);
        r.run();
        const std::string bytes = test::readFile((run / "timeseries.csv").string()) + test::readFile((run / "summary.json").string());
        if (threads == 1) bytes1 = bytes;
        else CHECK(bytes == bytes1);  // 1 and 2 threads: the same bytes
    }
    const fs::path run = d / "run1";
    const nlohmann::json s = nlohmann::json::parse(test::readFile((run / "summary.json").string()));
    const auto& ec = s.at("end_of_compression");
    std::printf("periodic spheres (27): e0 %.3f, Eq. 7 over the cell %.5g / %.5g / %.5g Pa, %ld steps\n", double(s.at("e0")),
                double(ec.at("love_weber_sxx_Pa")), double(ec.at("love_weber_syy_Pa")), double(ec.at("love_weber_szz_Pa")), long(s.at("steps")));
    for (const char* a : {"xx", "yy", "zz"}) {
        const double lw = ec.at(std::string("love_weber_s") + a + "_Pa");
        CHECK(lw == Approx(1e5).epsilon(0.01));  // the compression's stop tolerance
        CHECK(double(ec.at(std::string("wall_s") + a + "_Pa")) == lw);  // the boundary's stress is Eq. 7 itself: no walls
        CHECK(double(ec.at(std::string("love_weber_with_walls_s") + a + "_Pa")) == lw);
    }
    CHECK(double(s.at("core_solid_fraction_end_of_compression")) == Approx(1 / (1 + double(s.at("e0")))).epsilon(1e-12));  // all core
    const auto ts = rows(run / "timeseries.csv");
    REQUIRE(ts.size() > 5);
    const auto& last = ts.back();
    double H0 = 0;
    for (const auto& r : ts)
        if (r.at("stage") == 1 && H0 == 0) H0 = r.at("box_z_m") / (1 - r.at("eps1"));
    std::printf("last row: eps1 %.4f, box %.5f x %.5f x %.5f m, sxx %.4g syy %.4g szz %.4g Pa, p %.4g (bodies %.4g) Pa\n", last.at("eps1"),
                last.at("box_x_m"), last.at("box_y_m"), last.at("box_z_m"), last.at("sxx_wall_Pa"), last.at("syy_wall_Pa"), last.at("szz_wall_Pa"),
                last.at("p_with_walls_Pa"), last.at("p_bodies_Pa"));
    CHECK(last.at("eps1") >= 0.02);
    CHECK(last.at("box_z_m") == Approx(H0 * (1 - last.at("eps1"))).epsilon(1e-5));  // the CSV's 6 digits
    CHECK(last.at("p_with_walls_Pa") == last.at("p_bodies_Pa"));
    CHECK(last.at("szz_wall_Pa") > last.at("sxx_wall_Pa"));  // the axial stress rises above the confining one
    // The lateral servo holds sigma_0 within its rate limit at 2 % strain of a 27-body cell: 15 %.
    CHECK(last.at("sxx_wall_Pa") == Approx(1e5).epsilon(0.15));
    CHECK(last.at("syy_wall_Pa") == Approx(1e5).epsilon(0.15));

    // contacts/: every branch is the short one to the touching image (at most the two radii), and
    // some contacts cross a face (their partner's own position lies across the cell).
    int contacts = 0;
    double longest = 0;
    for (const auto& e : fs::directory_iterator(run / "contacts")) {
        if (e.path().extension() != ".bin") continue;
        const ContactSnapshot snap = readContactSnapshot(e.path().string());
        for (const auto& k : snap.contacts) {
            if (k.b < 0) continue;
            ++contacts;
            longest = std::max(longest, k.branch.norm());
        }
    }
    int crossFace = 0;
    {
        TriaxialRun done(c, run.string(), true);  // the final state
        for (const auto& r : done.simulation().contacts()) crossFace += !r.shift.isZero();
    }
    std::printf("contacts/: %d body contacts, longest branch %.4f m; %d of the last step's contacts cross a face\n", contacts, longest, crossFace);
    CHECK(contacts > 50);
    // 2 r = 0.02 m (0.5 voxel of slack): a branch to the partner's own position across the cell
    // would be ~0.04 m or more.
    CHECK(longest <= 0.0205);
    CHECK(crossFace > 0);
    CHECK(test::readFile((run / "vtk" / "walls_000000.vtp").string()).find("NumberOfPolys=\"6\"") != std::string::npos);  // the cell's faces
}

TEST_CASE("periodic triaxial: stopped mid-shear and resumed ends identical to an uninterrupted run", "[triaxial][periodic]")
{
    const fs::path d = test::scratchDir("triaxial-periodic-resume");
    const TriaxialConfig c = periodicSpheres(d);
    {
        TriaxialRun whole(c, (d / "whole").string(), false);
        whole.run();
    }
    {
        TriaxialRun part(c, (d / "part").string(), false);
        Callbacks cb;
        cb.stop = [&] { return part.status().stage == TriaxialStage::Shear && part.simulation().steps() % 1000 == 350; };
        REQUIRE_THROWS_AS(part.run(cb), Interrupted);
    }
    TriaxialRun resumed(c, (d / "part").string(), true);
    resumed.run();
    for (const char* f : {"timeseries.csv", "summary.json", "micro.csv", "checkpoint.bin"})
        CHECK(test::readFile((d / "whole" / f).string()) == test::readFile((d / "part" / f).string()));
}

TEST_CASE("periodic triaxial configs: what a cell cannot run is refused before anything is written", "[triaxial][periodic]")
{
    const fs::path d = test::scratchDir("triaxial-periodic-errors");
    auto message = [&](const std::string& toml) {
        std::ofstream(d / "c.toml") << toml;
        try {
            readTriaxialConfig((d / "c.toml").string());
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string ok = "[shapes]\nfiles = [\"a.stl\"]\n";
    CHECK(message(ok + "[boundary]\nkind = \"periodic\"\n").empty());
    CHECK_THAT(message(ok + "[boundary]\nkind = \"torus\"\n"), Catch::Contains("boundary.kind: unknown value 'torus'"));
    CHECK_THAT(message(ok + "[boundary]\nkind = \"periodic\"\n[contact]\nwall_friction = 0.2\n"),
               Catch::Contains("contact.wall_friction: a periodic cell has no walls"));
    CHECK(message(ok + "[contact]\nwall_friction = 0.2\n").empty());  // walls: the default
    CHECK(readTriaxialConfigText(ok, "c.toml").boundary == TriaxialBoundary::Walls);
    const TriaxialConfig example = readTriaxialConfig(std::string(LSGRAIN_SOURCE_DIR) + "/docs/examples/triaxial_periodic_small.toml");
    CHECK(example.periodic());
    CHECK(example.files.size() * std::size_t(example.copies) == 144);  // as its comment says
    for (const auto& f : example.files) CHECK(fs::exists(f));

    // 8 spheres pack into a cell ~0.036 m wide (at solid fraction 0.7), 0.016 m high at 55 % axial strain: below the
    // 0.021 m (D + skin) a sphere needs not to reach its own image.
    TriaxialConfig few = periodicSpheres(d);
    few.copies = 8, few.axialStrain = 0.55;
    const std::string folder = (d / "few").string();
    CHECK_THROWS_WITH(TriaxialRun(few, folder, false), Catch::Contains("shapes.copies: 8 bodies make a periodic cell") &&
                                                            Catch::Contains("the largest body needs not to reach its own image"));
    CHECK_FALSE(fs::exists(folder));

    // Another engine (LIGGGHTS) is handed the periodic Simulation with its cell and image counts
    // (liggghts/liggghts_engine.h runs it; tests/cli/triaxial_periodic.sh compares its bytes).
    struct CellEngine : TriaxialEngine {
        bool periodic = false;
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        std::size_t images = 0;
        void start(const Simulation& sim, const std::string&) override
        {
            periodic = sim.periodic(), size = sim.cell().H.diagonal(), images = sim.images().size();
        }
        void resume(const Simulation&, const std::string&) override {}
        void control(const TriaxialWallControl&) override {}
        void run(long) override {}
        void copyState(Simulation&, bool) override {}
        void save(const std::string&) override {}
    };
    TriaxialSetup setup;
    auto engine = std::make_shared<CellEngine>();
    setup.engine = engine;
    const std::string other = (d / "engine").string();
    const TriaxialConfig pc = periodicSpheres(d);
    {
        TriaxialRun run(pc, other, false, {}, setup);
    }
    CHECK(engine->periodic);
    CHECK(engine->images == std::size_t(pc.copies));
    CHECK(engine->size.minCoeff() > 0);
}
