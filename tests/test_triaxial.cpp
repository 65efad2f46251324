// Triaxial protocol (triaxial/): config errors, the end of isotropic compression (Love-Weber
// against the walls), kill-and-resume giving the uninterrupted run's state bit for bit.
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
#include <regex>
#include <set>
#include <sstream>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return test::scratchDir("triaxial-" + name); }

std::string readAll(const fs::path& p) { return test::readFile(p.string()); }

/// Level-set spheres (the control case): 27 of radius 10 mm, frictionless compression to 100 kPa,
/// then a short shear (2 % at a rate giving an inertial number ~1e-3).
TriaxialConfig sphereConfig(const fs::path& dir)
{
    auto g = test::sphereGrid(0.01, 10);
    g->setName("sphere");
    writeVdb((dir / "sphere.vdb").string(), {g});
    TriaxialConfig c;
    c.files = {(dir / "sphere.vdb").string()};
    c.copies = 27, c.nodes = 500, c.density = 2700 * 100.0, c.densityScaling = 1;
    c.law.mode = LinearLawParams::Mode::deepest;
    c.law.restitution = 0.5;
    c.solidFraction = 0.15, c.stressTolerance = 0.01, c.kineticRatio = 1e-8;
    c.strainRate = 0.02, c.axialStrain = 0.02;
    c.servoMaxSpeed = 0.2, c.localDamping = 0.3;
    c.outputEvery = 200, c.checkpointEvery = 1000;
    return c;
}

}  // namespace

TEST_CASE("triaxial config: unknown keys, bad values, empty libraries are errors naming the key", "[triaxial]")
{
    const fs::path d = scratch("config");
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
    CHECK(message(ok).empty());
    CHECK(message(ok + "[contact]\nkn = -1\n").find("contact.kn: must lie in") != std::string::npos);
    CHECK(message(ok + "[shear]\nstrain_rat = 0.01\n").find("shear.strain_rat: unknown key") != std::string::npos);
    CHECK(message("[shapes]\nfiles = []\n").find("shapes.files: the shape library is empty") != std::string::npos);
    CHECK(message(ok + "[contact]\nmode = \"hertz\"\n").find("contact.mode: unknown value 'hertz'") != std::string::npos);
    CHECK(message(ok + "[output\n").find("c.toml:") != std::string::npos);  // a TOML syntax error with its line
    std::ofstream(d / "c.toml") << ok;
    const TriaxialConfig c = readTriaxialConfig((d / "c.toml").string());
    CHECK(c.files[0] == (d / "a.stl").string());  // relative to the config
    // An unreadable shape file stops the run before anything is written.
    TriaxialConfig bad = c;
    std::ofstream(d / "broken.vdb") << "not a vdb";
    bad.files = {(d / "broken.vdb").string()};
    CHECK_THROWS_WITH(TriaxialRun(bad, (d / "run").string(), false), Catch::Contains("broken.vdb"));
    CHECK_FALSE(fs::exists(d / "run"));
}

TEST_CASE("the example configs parse with the values they state", "[triaxial]")
{
    const std::string ex = std::string(LSGRAIN_SOURCE_DIR) + "/docs/examples/";
    const TriaxialConfig paper = readTriaxialConfig(ex + "paper.toml");
    CHECK(paper.count == 15000);
    CHECK(paper.law.kn == 4e6);
    CHECK(paper.law.ks == 4e6);
    CHECK(paper.friction == 0.5);
    CHECK(paper.strainRate == 0.01);
    CHECK(paper.axialStrain == 0.55);
    CHECK(paper.confining == 1e5);
    CHECK(paper.kineticRatio == 1e-10);
    const TriaxialConfig small = readTriaxialConfig(ex + "triaxial_small.toml");
    CHECK(small.files.size() == 12);
    for (const auto& f : small.files) CHECK(fs::exists(f));  // the bundled assets
    // every triaxial example is a valid config (the shape files of some are made by the commands
    // in their header, so only the keys and values are checked here)
    int n = 0;
    for (const auto& e : fs::directory_iterator(ex)) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() != ".toml" || name.rfind("study_", 0) == 0) continue;
        INFO(name);
        CHECK_NOTHROW(readTriaxialConfig(e.path().string()));
        ++n;
    }
    CHECK(n >= 6);
}

TEST_CASE("triaxial on level-set spheres: Love-Weber agrees with the walls at the end of compression", "[triaxial]")
{
    const fs::path d = scratch("spheres");
    const TriaxialConfig c = sphereConfig(d);
    TriaxialRun run(c, (d / "run").string(), false);
    run.run();
    const nlohmann::json s = nlohmann::json::parse(readAll(d / "run" / "summary.json"));
    const auto& ec = s.at("end_of_compression");
    std::printf("spheres (27): e0 %.3f, walls %.4g / %.4g / %.4g Pa, Love-Weber with walls %.4g / %.4g / %.4g, Eq. 7 (body contacts) "
                "%.4g / %.4g / %.4g, %ld steps\n",
                double(s.at("e0")), double(ec.at("wall_sxx_Pa")), double(ec.at("wall_syy_Pa")), double(ec.at("wall_szz_Pa")),
                double(ec.at("love_weber_with_walls_sxx_Pa")), double(ec.at("love_weber_with_walls_syy_Pa")),
                double(ec.at("love_weber_with_walls_szz_Pa")), double(ec.at("love_weber_sxx_Pa")), double(ec.at("love_weber_syy_Pa")),
                double(ec.at("love_weber_szz_Pa")), long(s.at("steps")));
    for (const char* a : {"xx", "yy", "zz"}) {
        const double wall = ec.at(std::string("wall_s") + a + "_Pa");
        CHECK(wall == Approx(1e5).epsilon(0.01));  // the compression's stop tolerance
        CHECK(double(ec.at(std::string("love_weber_with_walls_s") + a + "_Pa")) == Approx(wall).epsilon(0.03));  // the acceptance's 3 %
    }
    CHECK(double(s.at("e0")) > 0.3);
    CHECK(fs::exists(d / "run" / "vtk" / "bodies.pvd"));

    // The last row's inertial numbers: the configured rate's, and the current height's, which must
    // be that times H0/H = 1/(1 - eps1) (engineering eps1); the CSV prints both to 3 significant
    // digits (0.5 % each), hence 1.1 %.
    std::istringstream csv(readAll(d / "run" / "timeseries.csv"));
    std::string header, line, last;
    std::getline(csv, header);
    while (std::getline(csv, line)) last = line;
    auto column = [](const std::string& row, const std::string& head, const std::string& name) {
        std::istringstream h(head), r(row);
        std::string hn, v;
        while (std::getline(h, hn, ',') && std::getline(r, v, ','))
            if (hn == name) return std::stod(v);
        FAIL("no column " << name);
        return 0.0;
    };
    const double eps1 = column(last, header, "eps1"), I = column(last, header, "inertial_number");
    REQUIRE(eps1 > 0.01);
    REQUIRE(I > 0);
    CHECK(column(last, header, "inertial_number_current") == Approx(I / (1 - eps1)).epsilon(0.011));
    CHECK(double(s.at("max_inertial_number_current_height")) >= double(s.at("max_inertial_number")));
}

TEST_CASE("triaxial: a run stopped mid-shear and resumed ends identical to an uninterrupted one", "[triaxial]")
{
    const fs::path d = scratch("resume");
    TriaxialConfig c = sphereConfig(d);
    c.contactsEvery = 2000;  // contact snapshots through the shear, compared below
    {
        TriaxialRun whole(c, (d / "whole").string(), false);
        whole.run();
    }
    long stoppedAt = 0;
    {
        TriaxialRun part(c, (d / "part").string(), false);
        // Stop in the shear stage, a little after a checkpoint (rows written after it are dropped on resume).
        Callbacks cb;
        cb.stop = [&] { return part.status().stage == TriaxialStage::Shear && (stoppedAt = part.simulation().steps()) % 1000 == 350; };
        REQUIRE_THROWS_AS(part.run(cb), Interrupted);
    }
    TriaxialRun resumed(c, (d / "part").string(), true);
    resumed.run();
    TriaxialRun whole(c, (d / "whole").string(), true);  // the finished run's final checkpoint
    const auto& a = whole.simulation().bodies();
    const auto& b = resumed.simulation().bodies();
    bool same = a.size() == b.size();
    for (std::size_t i = 0; same && i < a.size(); ++i) same = a[i].x == b[i].x && a[i].v == b[i].v && a[i].q.coeffs() == b[i].q.coeffs();
    std::printf("resume: stopped at step %ld, resumed to %ld; final states %s; time series %s\n", stoppedAt, resumed.simulation().steps(),
                same ? "bit-identical" : "DIFFER",
                readAll(d / "whole" / "timeseries.csv") == readAll(d / "part" / "timeseries.csv") ? "identical" : "DIFFER");
    CHECK(stoppedAt > 0);
    CHECK(same);
    CHECK(readAll(d / "whole" / "timeseries.csv") == readAll(d / "part" / "timeseries.csv"));
    CHECK(readAll(d / "whole" / "summary.json") == readAll(d / "part" / "summary.json"));
    CHECK(readAll(d / "whole" / "micro.csv") == readAll(d / "part" / "micro.csv"));
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d / "whole" / "contacts")) names.push_back(e.path().filename().string());
    int partFiles = 0, differ = 0;
    for (const auto& e : fs::directory_iterator(d / "part" / "contacts")) ++partFiles;
    for (const auto& n : names) differ += readAll(d / "whole" / "contacts" / n) != readAll(d / "part" / "contacts" / n);
    CHECK(names.size() > 6);
    CHECK(partFiles == int(names.size()));
    CHECK(differ == 0);
    // Bodies with every contact snapshot: each snapshot's time is a bodies.pvd time, so
    // analyze's force chains and the bodies agree on ParaView's time slider; resume keeps the series.
    const std::string pvd = readAll(d / "whole" / "vtk" / "bodies.pvd");
    std::set<std::string> times;
    const std::regex timestep("timestep=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), timestep); it != std::sregex_iterator(); ++it) times.insert((*it)[1]);
    int matched = 0, snapshots = 0;
    for (const auto& n : names) {
        if (fs::path(n).extension() != ".bin") continue;
        ++snapshots;
        char t[64];
        std::snprintf(t, sizeof t, "%.9g", readContactSnapshot((d / "whole" / "contacts" / n).string()).time);
        matched += int(times.count(t));
    }
    CHECK(snapshots > 3);
    CHECK(matched == snapshots);
    CHECK(readAll(d / "part" / "vtk" / "bodies.pvd") == pvd);
}
