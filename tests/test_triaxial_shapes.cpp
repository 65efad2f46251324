// [long] The paper's trend (Fig. 10) at small scale: the bundled ballast-like particles, fresh and
// abraded to 30 % by Firey's law, and level-set spheres, each as a 96-particle specimen taken
// through isotropic compression (100 kPa) and shear to 55 % at an inertial number ~1e-3.
// Runs are deterministic (seeded, thread-count independent), so the ordering checked here is
// a property of these specimens, not a random draw; with 96 particles the values themselves carry
// the scatter of a small specimen (the paper: 15,000).
#include "lsgrain/abrasion/abrade_levels.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/micro/analyze_run.h"
#include "lsgrain/particle.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include "dem_support.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

nlohmann::json runSpecimen(TriaxialConfig c, const fs::path& dir)
{
    c.count = 96, c.nodes = 1000;
    c.law.mode = LinearLawParams::Mode::deepest;
    c.law.restitution = 0.5;
    c.friction = 0.5;
    c.solidFraction = 0.04, c.stressTolerance = 0.02, c.kineticRatio = 1e-8;
    c.axialStrain = 0.55, c.servoMaxSpeed = 0.2, c.localDamping = 0.3;
    c.outputEvery = 1000, c.checkpointEvery = 1000000, c.contactsEvery = 4000;
    fs::remove_all(dir);
    TriaxialRun run(c, dir.string(), false);
    run.run();
    std::ifstream f(dir / "summary.json");
    return nlohmann::json::parse(f);
}

}  // namespace

TEST_CASE("triaxial: fresh ballast shapes are stronger than abraded ones and than spheres", "[triaxial][long]")
{
    const fs::path root = fs::temp_directory_path() / "lsgrain-test-triaxial-shapes";
    fs::create_directories(root / "abraded");
    std::vector<std::string> vdbs;
    for (int k = 0; k < 12; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "ballast_%03d", k);
        const auto grid = makeParticle(loadMesh(std::string(LSGRAIN_SOURCE_DIR) + "/assets/particles/" + name + ".stl"), {});
        AbrasionOptions ao;
        ao.levelsPct = {30};
        const auto levels = abradeToLevels(*grid, ao);
        openvdb::GridPtrVec out;
        for (const auto& l : levels) {
            l.grid->setName(levelName(l.targetPct));
            out.push_back(l.grid);
        }
        vdbs.push_back((root / "abraded" / (std::string(name) + ".vdb")).string());
        writeVdb(vdbs.back(), out);
    }
    TriaxialConfig fresh, abraded, spheres;
    fresh.files = abraded.files = vdbs;
    fresh.grid = "A00.0", abraded.grid = "A30.0";
    fresh.densityScaling = abraded.densityScaling = 100, fresh.strainRate = abraded.strainRate = 0.014;  // I ~ 1e-3
    // Five sizes, D = 16..24 mm at 0.8 mm voxels: equal spheres in a box this small order into
    // layers and slip layer on layer (a 300-body monodisperse run: phi 9-21 deg from row to row).
    for (int k = 0; k < 5; ++k) {
        const double R = 0.008 + 0.001 * k;
        auto sphere = test::sphereGrid(R, R / 0.0008);
        sphere->setName("sphere");
        const fs::path path = root / ("sphere" + std::to_string(k) + ".vdb");
        writeVdb(path.string(), {sphere});
        spheres.files.push_back(path.string());
    }
    spheres.strainRate = 0.2;  // I ~ 7e-4 at density 2700
    const auto f = runSpecimen(fresh, root / "fresh"), a = runSpecimen(abraded, root / "abraded_run"), s = runSpecimen(spheres, root / "spheres");
    for (const auto& [name, j] : {std::pair{"fresh", f}, {"abraded 30 %", a}, {"spheres", s}})
        std::printf("triaxial, 96 %s: e0 %.3f (core solid fraction %.3f), phi_peak %.1f deg, phi_c %.1f deg, e_c %.3f, max I %.1e\n", name,
                    double(j.at("e0")), double(j.at("core_solid_fraction_end_of_compression")), double(j.at("phi_peak_deg")),
                    double(j.at("critical_state").at("phi_c_deg")), double(j.at("critical_state").at("e_c")), double(j.at("max_inertial_number")));
    const double phiF = f.at("critical_state").at("phi_c_deg"), phiA = a.at("critical_state").at("phi_c_deg"),
                 phiS = s.at("critical_state").at("phi_c_deg");
    CHECK(phiF > phiA);  // Fig. 10a: phi_c falls with abrasion
    CHECK(phiF > phiS);  // angular shapes interlock
    CHECK(double(f.at("critical_state").at("e_c")) > double(a.at("critical_state").at("e_c")));  // Fig. 10b
    CHECK(double(f.at("e0")) > double(a.at("e0")));
    CHECK(double(f.at("max_inertial_number")) < 1.5e-3);
    // Micromechanics of the same runs (paper section 5) from their contact snapshots.
    std::map<std::string, nlohmann::json> micro;
    for (const auto& [name, dir] : {std::pair{"fresh", root / "fresh"}, {"abraded 30 %", root / "abraded_run"}, {"spheres", root / "spheres"}}) {
        const AnalyzeResult r = analyzeRun(dir.string());
        std::ifstream sf(dir / "analysis" / "summary.json");
        const nlohmann::json cs = nlohmann::json::parse(sf).at("critical_state");
        micro[name] = cs;
        std::printf("micro, 96 %s (%d snapshots in the critical state): q/p %.4f, Eq. 10 %.4f, Eq. 11 %.4f (a_c %.3f a_n %.3f a_t %.3f a_cf %.3f a_s %.3f), "
                    "I_m %.3f, mean ft/fn %.3f, sliding %.3f\n", name, r.critical, double(cs["q_over_p_bodies"]), double(cs["eq10_sum"]),
                    double(cs["anisotropy_sum"]), double(cs["a_c"]), double(cs["a_n"]), double(cs["a_t"]), double(cs["a_cf"]), double(cs["a_s"]),
                    double(cs["I_m"]), double(cs["mean_ft_over_fn"]), double(cs["sliding_fraction"]));
        std::printf("micro, 96 %s: (q/p, w) per alpha_c group:", name);
        for (const char* g : {"0_10", "10_20", "20_30", "30_40", "40_50", "50_60", "60_70", "70_80", "above_80"})
            std::printf(" %s (%.3f, %.3f)", g, double(cs[std::string("qp_") + g]), double(cs[std::string("w_") + g]));
        std::printf("\n");
        REQUIRE(r.critical >= 3);
        CHECK(double(cs["eq10_sum"]) == Approx(double(cs["q_over_p_bodies"])).epsilon(1e-9));  // Eq. 10: an identity, to rounding
        CHECK(double(cs["anisotropy_sum"]) == Approx(double(cs["q_over_p_bodies"])).epsilon(0.1));  // Eq. 11 within the paper's 10 %
        CHECK(double(cs["I_m"]) <= 0.5 + 1e-9);  // Coulomb: f_t <= mu f_n at every contact
    }
    const auto &mf = micro["fresh"], &ma = micro["abraded 30 %"], &ms = micro["spheres"];
    auto wSum = [](const nlohmann::json& cs, std::initializer_list<const char*> groups) {
        double w = 0;
        for (const char* g : groups) w += double(cs[std::string("w_") + g]);
        return w;
    };
    // Fig. 14b: abrasion moves weight from the large-alpha_c groups to the small ones.
    CHECK(wSum(mf, {"30_40", "40_50", "50_60", "60_70", "70_80"}) > wSum(ma, {"30_40", "40_50", "50_60", "60_70", "70_80"}));
    CHECK(wSum(ms, {"0_10"}) > 0.99);  // spheres: every branch along its normal
    // Fig. 14a as its text reads: (q^j/p^j)_c falls with alpha_c (fresh: the well-populated groups).
    CHECK(double(mf["qp_0_10"]) > double(mf["qp_40_50"]));
    // Fig. 15b: friction mobilization falls with abrasion, spheres lowest.
    CHECK(double(mf["I_m"]) > double(ma["I_m"]));
    CHECK(double(ma["I_m"]) > double(ms["I_m"]));
    fs::remove_all(root);
}
