// The paper's study as one call (study/triaxial_study.h): a two-level study on a tiny
// set runs end to end; its table equals each level's own summaries; a study stopped in its second
// level and resumed gives the uninterrupted study's table; bad configs write nothing.
#include "support.h"

#include "lsgrain/abrasion/abrade_files.h"
#include "lsgrain/generate/ballast_generator.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/dem/shape_library.h"
#include "lsgrain/study/study_estimate.h"
#include "lsgrain/study/triaxial_study.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <atomic>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace lsgrain;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

fs::path scratch(const std::string& name) { return test::scratchDir("study-" + name); }

std::string readAll(const fs::path& p) { return test::readFile(p.string()); }

/// Two generated shapes x 4 copies, 300 nodes, a fast shear to eps1 0.45: ~1 s a level.
fs::path tinyConfig(const fs::path& d, const std::string& study)
{
    fs::create_directories(d / "shapes");
    BallastOptions g;
    g.count = 2, g.seed = 5;
    int k = 0;
    for (const auto& p : generateBallast(g)) saveMesh(p.mesh, (d / "shapes" / ("b" + std::to_string(k++) + ".stl")).string());
    std::ofstream f(d / "study.toml");
    f << "[shapes]\nfiles = [\"shapes\"]\ncopies = 4\nnodes = 300\nresolution = 20\n"
         "[contact]\nmode = \"deepest\"\nkn = 4e6\nks = 4e6\nrestitution = 0.5\nfriction = 0.5\n"
         "[specimen]\nsolid_fraction = 0.04\nseed = 1\n"
         "[isotropic]\nstress = 1e5\ntolerance = 0.02\nkinetic_ratio = 1e-8\nmax_steps = 400000\n"
         "[shear]\nstrain_rate = 0.2\naxial_strain = 0.45\n[servo]\nalpha = 0.05\nmax_speed = 0.2\n"
         "[integration]\ntime_step_factor = 0.2\nlocal_damping = 0.3\ndensity_scaling = 100.0\n"
         "[output]\nevery = 500\ncheckpoint_every = 2000\ncontacts_every = 2000\n"
      << study;
    return d / "study.toml";
}

/// `config` without its shapes.resolution, which a study reusing an abrasion folder refuses (nothing is abraded).
fs::path withoutResolution(const fs::path& config)
{
    std::string text = readAll(config);
    text.erase(text.find("resolution = 20\n"), 16);
    std::ofstream(config) << text;
    return config;
}

std::size_t entries(const fs::path& dir)
{
    return fs::exists(dir) ? std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) : 0;
}

}  // namespace

TEST_CASE("study: two levels end to end, the table is each level's own summaries", "[study][triaxial]")
{
    const fs::path d = scratch("e2e");
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n").string());
    const auto r = runTriaxialStudy(cfg, (d / "out").string(), false);
    REQUIRE(r.rows.size() == 2);
    const auto csv = readAll(d / "out" / "levels.csv");
    REQUIRE(std::count(csv.begin(), csv.end(), '\n') == 3);
    const nlohmann::json table = nlohmann::json::parse(readAll(d / "out" / "levels.json"));
    for (int i = 0; i < 2; ++i) {
        const std::string level = i == 0 ? "A00.0" : "A20.0";
        const auto s = nlohmann::json::parse(readAll(d / "out" / level / "summary.json"));
        const auto a = nlohmann::json::parse(readAll(d / "out" / level / "analysis" / "summary.json"));
        const auto& row = table[i];
        // The same numbers, read back from the level's own files (JSON round trip: exact).
        CHECK(row["level_pct"] == (i == 0 ? 0.0 : 20.0));
        CHECK(row["particles"] == s["particles"]);
        CHECK(row["e0"] == s["e0"]);
        CHECK(row["phi_p_deg"] == s["phi_peak_deg"]);
        CHECK(row["phi_c_deg"] == s["critical_state"]["phi_c_deg"]);
        CHECK(row["e_c"] == s["critical_state"]["e_c"]);
        CHECK(row["q_over_p_c_with_walls"] == s["critical_state"]["q_over_p_c_with_walls"]);
        CHECK(row["q_over_p_c_bodies"] == a["critical_state"]["q_over_p_bodies"]);
        CHECK(row["I_m_c"] == a["critical_state"]["I_m"]);
        CHECK(row["I_m_c_mean_of_ratios"] == a["critical_state"]["mean_ft_over_fn"]);
        for (const char* k : {"a_c", "a_n", "a_t", "a_cf", "a_s"}) CHECK(row[std::string(k) + "_c"] == a["critical_state"][k]);
        CHECK(row["w_0_10_c"] == a["critical_state"]["w_0_10"]);
        CHECK(row["max_inertial_number"] == s["max_inertial_number"]);
        CHECK(row["shapes"] == 2.0);
    }
    // Abraded 20 % (measured to the landing tolerance 0.01 %) and rounder than fresh (section 3.2).
    CHECK(table[1]["mass_loss_pct"].get<double>() == Approx(20.0).margin(0.011));
    CHECK(table[1]["alpha_p_mean_deg"].get<double>() < table[0]["alpha_p_mean_deg"].get<double>());
    // One abrasion for the study: one .vdb per shape holding both levels.
    CHECK(fs::exists(d / "out" / "abrasion" / "b0.vdb"));
    CHECK(fs::exists(d / "out" / "abrasion" / "b1.vdb"));
    // A second start in the same folder is refused; resume of a finished study redoes nothing.
    REQUIRE_THROWS_WITH(runTriaxialStudy(cfg, (d / "out").string(), false), Contains("holds a study already"));
    const auto again = runTriaxialStudy(cfg, (d / "out").string(), true);
    CHECK(readAll(d / "out" / "levels.csv") == csv);
}

TEST_CASE("study: a reused abrasion folder gives the same level as the study that abraded it", "[study][triaxial]")
{
    const fs::path d = scratch("reuse");
    const auto first = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n").string());
    const auto whole = runTriaxialStudy(first, (d / "whole").string(), false);
    // A new folder (not made yet), one level, the first study's abrasion: nothing is abraded again.
    const auto cfg = readTriaxialStudyConfig(withoutResolution(tinyConfig(d, "[study]\nlevels = [20]\nabrasion = \"whole/abrasion\"\n")).string());
    const auto r = runTriaxialStudy(cfg, (d / "reused" / "deeper").string(), false);
    CHECK(!fs::exists(d / "reused" / "deeper" / "abrasion"));
    const nlohmann::json a = nlohmann::json::parse(readAll(d / "whole" / "levels.json"));
    const nlohmann::json b = nlohmann::json::parse(readAll(d / "reused" / "deeper" / "levels.json"));
    REQUIRE(b.size() == 1);
    // The same grids, seed and protocol: the same run (deterministic), so the rows are equal.
    CHECK(b[0] == a[1]);
    CHECK(readAll(d / "reused" / "deeper" / "A20.0" / "timeseries.csv") == readAll(d / "whole" / "A20.0" / "timeseries.csv"));
}

TEST_CASE("study: levels side by side give the same files as levels in turn, also stopped and resumed", "[study][triaxial]")
{
    const fs::path d = scratch("side-by-side");
    const auto inTurn = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n").string());
    runTriaxialStudy(inTurn, (d / "turn").string(), false);
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nlevels_at_once = 2\n").string());
    REQUIRE(cfg.levelsAtOnce == 2);
    auto sameAsInTurn = [&](const fs::path& out) {
        // Each level is deterministic whatever its thread count: the bytes agree.
        CHECK(readAll(out / "levels.csv") == readAll(d / "turn" / "levels.csv"));
        for (const char* level : {"A00.0", "A20.0"})
            CHECK(readAll(out / level / "timeseries.csv") == readAll(d / "turn" / level / "timeseries.csv"));
    };
    std::mutex m;
    std::set<std::string> running;  // levels seen in progress at once
    std::size_t most = 0;
    Callbacks watch;
    watch.progress = [&](const Progress& p) {
        std::lock_guard<std::mutex> lock(m);
        if (p.stage == "compression" || p.stage == "shear") running.insert(p.item);
        if (p.stage == "analysis") running.erase(p.item);
        most = std::max(most, running.size());
    };
    runTriaxialStudy(cfg, (d / "side").string(), false, watch);
    CHECK(most == 2);  // both levels were running at one time
    sameAsInTurn(d / "side");
    // Stopped while both run (the stop is polled from both threads), then resumed side by side.
    std::atomic<int> polls{0};
    std::atomic<bool> bothRunning{false};  // not in the abrasion nor while a level is still placing
    std::set<std::string> compressing;
    Callbacks cut;
    cut.progress = [&](const Progress& p) {
        std::lock_guard<std::mutex> lock(m);
        if (p.stage == "compression") compressing.insert(p.item);
        bothRunning = compressing.size() == 2;
    };
    cut.stop = [&] { return bothRunning && ++polls > 200; };
    REQUIRE_THROWS_AS(runTriaxialStudy(cfg, (d / "cut").string(), false, cut), Interrupted);
    CHECK(fs::exists(d / "cut" / "A00.0" / "checkpoint.bin"));  // each level wrote its checkpoint
    CHECK(fs::exists(d / "cut" / "A20.0" / "checkpoint.bin"));
    CHECK(!fs::exists(d / "cut" / "levels.csv"));
    runTriaxialStudy(cfg, (d / "cut").string(), true);
    sameAsInTurn(d / "cut");
}

TEST_CASE("study: stopped in the second level and resumed, the table equals an uninterrupted study's", "[study][triaxial]")
{
    const fs::path d = scratch("resume");
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n").string());
    runTriaxialStudy(cfg, (d / "whole").string(), false);
    Callbacks cb;
    int calls = 0;
    bool inSecond = false;
    cb.stop = [&] { return inSecond && ++calls > 30; };  // polled every step: 30 steps into level 2's run
    std::vector<std::string> stages;  // the study's progress: abrasion per shape, then stages per level
    cb.progress = [&](const Progress& p) {
        inSecond = p.item == "A20.0" && p.stage != "abrasion";
        if (stages.empty() || stages.back() != p.item + " " + p.stage) stages.push_back(p.item + " " + p.stage);
    };
    REQUIRE_THROWS_AS(runTriaxialStudy(cfg, (d / "cut").string(), false, cb), Interrupted);
    auto has = [&](const std::string& s) { return std::find(stages.begin(), stages.end(), s) != stages.end(); };
    std::string seen;
    for (const auto& s : stages) seen += s + "; ";
    INFO(seen);
    REQUIRE(!stages.empty());
    CHECK(stages.front().find(" abrasion") != std::string::npos);  // the shape files first
    CHECK(has("A00.0 placing"));
    CHECK(has("A00.0 compression"));
    CHECK(has("A00.0 shear"));
    CHECK(has("A00.0 analysis"));
    CHECK(has("A20.0 placing"));
    REQUIRE(fs::exists(d / "cut" / "A00.0" / "analysis" / "summary.json"));
    REQUIRE(!fs::exists(d / "cut" / "levels.csv"));
    runTriaxialStudy(cfg, (d / "cut").string(), true);
    CHECK(readAll(d / "cut" / "levels.csv") == readAll(d / "whole" / "levels.csv"));
    CHECK(readAll(d / "cut" / "A20.0" / "timeseries.csv") == readAll(d / "whole" / "A20.0" / "timeseries.csv"));
}

TEST_CASE("study with seeds: runs.csv holds each run's own summary, levels.csv their means and intervals; resumed in a second seed the same", "[study][triaxial]")
{
    const fs::path d = scratch("seeds");
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nseeds = [1, 2]\n").string());
    const auto r = runTriaxialStudy(cfg, (d / "whole").string(), false);
    REQUIRE(r.rows.size() == 2);
    REQUIRE(r.runs.size() == 4);
    const nlohmann::json runs = nlohmann::json::parse(readAll(d / "whole" / "runs.json"));
    const nlohmann::json levels = nlohmann::json::parse(readAll(d / "whole" / "levels.json"));
    REQUIRE(runs.size() == 4);
    REQUIRE(levels.size() == 2);
    for (int i = 0; i < 2; ++i) {
        const std::string level = i == 0 ? "A00.0" : "A20.0";
        std::map<std::string, std::vector<double>> x;  // per quantity, the seeds' values from their own summaries
        for (int k = 0; k < 2; ++k) {
            const fs::path run = d / "whole" / level / ("seed_" + std::to_string(k + 1));
            const auto s = nlohmann::json::parse(readAll(run / "summary.json"));
            const auto a = nlohmann::json::parse(readAll(run / "analysis" / "summary.json"));
            const auto& row = runs[2 * i + k];
            CHECK(row["seed"] == double(k + 1));
            CHECK(row["level_pct"] == (i == 0 ? 0.0 : 20.0));
            CHECK(row["e0"] == s["e0"]);  // JSON round trip: exact
            CHECK(row["phi_c_deg"] == s["critical_state"]["phi_c_deg"]);
            CHECK(row["e_c"] == s["critical_state"]["e_c"]);
            CHECK(row["I_m_c"] == a["critical_state"]["I_m"]);
            x["e0"].push_back(s["e0"]), x["phi_c_deg"].push_back(s["critical_state"]["phi_c_deg"]);
            x["e_c"].push_back(s["critical_state"]["e_c"]), x["I_m_c"].push_back(a["critical_state"]["I_m"]);
            // The seed is the specimen's: its effective config says so.
            CHECK(readAll(run / "effective_config.toml").find("seed = " + std::to_string(k + 1)) != std::string::npos);
        }
        CHECK(x["e0"][0] != x["e0"][1]);  // two specimens, not one run twice
        const auto& row = levels[i];
        CHECK(row["seeds"] == 2.0);
        CHECK(row["alpha_p_mean_deg"] == runs[2 * i]["alpha_p_mean_deg"]);  // the level's shapes: the same in both runs
        for (const auto& [q, v] : x) {
            INFO(level << " " << q);
            // Recomputed here: mean, sample s.d., and the half-width with t(0.975, 1) = tan(0.475 pi).
            const double mean = (v[0] + v[1]) / 2, sd = std::abs(v[0] - v[1]) / std::sqrt(2.0);
            const double half = std::tan(0.475 * M_PI) * sd / std::sqrt(2.0);
            CHECK(row[q].get<double>() == Approx(mean).epsilon(1e-14));
            CHECK(row[q + "_sd"].get<double>() == Approx(sd).epsilon(1e-12));
            CHECK(row[q + "_ci95"].get<double>() == Approx(half).epsilon(1e-6));  // the tabulated t to 7 digits
        }
    }
    // Stopped 30 steps into the second seed of the first level, then resumed: the same tables.
    Callbacks cb;
    int calls = 0;
    bool inSecond = false;
    cb.stop = [&] { return inSecond && ++calls > 30; };
    cb.progress = [&](const Progress& p) { inSecond = p.item == "A00.0/seed_2" && p.stage != "abrasion"; };
    REQUIRE_THROWS_AS(runTriaxialStudy(cfg, (d / "cut").string(), false, cb), Interrupted);
    REQUIRE(fs::exists(d / "cut" / "A00.0" / "seed_1" / "analysis" / "summary.json"));
    REQUIRE(!fs::exists(d / "cut" / "runs.csv"));
    runTriaxialStudy(cfg, (d / "cut").string(), true);
    CHECK(readAll(d / "cut" / "runs.csv") == readAll(d / "whole" / "runs.csv"));
    CHECK(readAll(d / "cut" / "levels.csv") == readAll(d / "whole" / "levels.csv"));
    // Resuming with other seeds is refused.
    const auto other = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nseeds = [1, 3]\n").string());
    REQUIRE_THROWS_WITH(runTriaxialStudy(other, (d / "cut").string(), true), Contains("study.seeds differs from the stopped study's"));
    // Bad seeds: one line naming the key.
    for (const char* bad : {"[]", "[1, 1]", "[-1]", "[\"a\"]", "[1.5]", "3"})
        REQUIRE_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, std::string("[study]\nseeds = ") + bad + "\n").string()), Contains("study.toml: study.seeds: "));
}

TEST_CASE("study estimate: per level and seed, the fresh run's estimate with dt scaled by the mass lost", "[study][triaxial]")
{
    const fs::path d = scratch("estimate");
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nseeds = [1, 2]\n").string());
    const StudyEstimate e = estimateStudy(cfg, 8e9);
    REQUIRE(e.runs.size() == 4);
    // The fresh set estimated here, as TriaxialRun loads it (8 bodies cycling over the 2 shapes).
    ShapeLibraryOptions so;
    so.nodes = cfg.triaxial.nodes, so.resolution = cfg.triaxial.resolution, so.density = cfg.triaxial.density * cfg.triaxial.densityScaling;
    const auto shapes = loadShapeLibrary(cfg.triaxial.files, so);
    const TriaxialEstimate fresh = estimateTriaxialRun(cfg.triaxial, shapes, {0, 1, 0, 1, 0, 1, 0, 1}, 8e9);
    CHECK(e.runs[0].levelPct == 0.0);
    CHECK(e.runs[1].seed == 2u);
    CHECK(e.runs[0].dt == fresh.dt);
    CHECK(e.runs[0].shearSteps == fresh.shearSteps);
    CHECK(e.runs[2].levelPct == 20.0);
    CHECK(e.runs[2].dt == Approx(fresh.dt * std::sqrt(0.8)).epsilon(1e-12));  // 20 % of the mass gone: dt ~ sqrt(m)
    CHECK(e.runs[3].shearSteps == Approx(fresh.shearSteps / std::sqrt(0.8)).epsilon(1e-12));
    CHECK(e.shearSteps == Approx(2 * fresh.shearSteps * (1 + 1 / std::sqrt(0.8))).epsilon(1e-12));
    CHECK(!fs::exists(d / "out"));  // nothing written
}

TEST_CASE("study with breakage: every level breaks grains, the table holds what broke", "[study][triaxial][breakage]")
{
    const fs::path d = test::scratchDir("study-breakage");
    const std::string breaks = "[breakage]\nenabled = true\nstrength = 2e6\nreference_diameter = 0.04\n";
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nbreakage = true\n" + breaks).string());
    REQUIRE(cfg.breakage);
    const auto r = runTriaxialStudy(cfg, (d / "out").string(), false);
    REQUIRE(r.rows.size() == 2);
    const nlohmann::json table = nlohmann::json::parse(readAll(d / "out" / "levels.json"));
    long broken = 0;
    for (int i = 0; i < 2; ++i) {
        const auto s = nlohmann::json::parse(readAll(d / "out" / (i == 0 ? "A00.0" : "A20.0") / "summary.json"));
        const auto& b = s["breakage"];
        std::printf("study with breakage, level %d: %ld broken, B_g %.3g %%, B_r %.3g\n", i, long(b["broken_grains"]), double(b["marsal_Bg_percent"]),
                    double(b["hardin_Br"]));
        CHECK(table[i]["broken_grains"] == b["broken_grains"]);
        CHECK(table[i]["fines_mass_kg"] == b["fines_mass_kg"]);
        CHECK(table[i]["marsal_Bg_pct"] == b["marsal_Bg_percent"]);
        CHECK(table[i]["hardin_Br"] == b["hardin_Br"]);
        broken += long(b["broken_grains"]);
    }
    CHECK(broken > 0);
    // The switch and the table agree or the config is refused.
    CHECK_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\nbreakage = true\n").string()),
                      Contains("study.breakage: true needs [breakage] enabled = true"));
    CHECK_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n" + breaks).string()),
                      Contains("breakage.enabled: a study breaks grains only with study.breakage = true"));
    CHECK_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nbreakage = 1\n").string()), Contains("study.breakage: must be true or false"));
}

TEST_CASE("study: bad configs are one clear error and write nothing", "[study][triaxial]")
{
    const fs::path d = scratch("bad");
    auto refused = [&](const std::string& study, const std::string& message) {
        const fs::path c = tinyConfig(d, study);
        INFO(study);
        REQUIRE_THROWS_WITH(runTriaxialStudy(readTriaxialStudyConfig(c.string()), (d / "out").string(), false), Contains(message));
        CHECK(entries(d / "out") == 0);
    };
    const fs::path c = tinyConfig(d, "[study]\nlevels = [0, 120]\n");
    REQUIRE_THROWS_WITH(readTriaxialStudyConfig(c.string()), Contains("study.toml: study.levels: abrasion level 120 % is outside [0, 100)"));
    REQUIRE_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 5, 5.01]\n").string()), Contains("both named A05.0"));
    REQUIRE_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevel = [0, 5]\n").string()), Contains("study.level: unknown key"));
    for (const char* bad : {"0", "2.5", "\"two\"", "100"})
        REQUIRE_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, std::string("[study]\nlevels_at_once = ") + bad + "\n").string()),
                            Contains("study.levels_at_once: must be an integer in [1, 64]"));
    REQUIRE_THROWS_WITH(readTriaxialStudyConfig(tinyConfig(d, "[study]\nabrasion = \"nowhere\"\n").string()),
                        Contains("study.abrasion:") && Contains("nowhere is not a folder"));
    // An abrasion folder that lacks a level the study asks for.
    AbradeFilesOptions ao;
    ao.abrasion.levelsPct = {10};
    ao.particle.resolution = 20;
    abradeFiles({(d / "shapes" / "b0.stl").string()}, (d / "ab10").string(), ao);
    {  // shapes.resolution applies only when the study abrades: refused with a reused folder, then removed
        const fs::path cr = tinyConfig(d, "[study]\nlevels = [0, 20]\nabrasion = \"ab10\"\n");
        REQUIRE_THROWS_WITH(readTriaxialStudyConfig(cr.string()), Contains("shapes.resolution: applies when the study abrades"));
        REQUIRE_THROWS_WITH(runTriaxialStudy(readTriaxialStudyConfig(withoutResolution(cr).string()), (d / "out").string(), false), Contains("b0.vdb: has no grid A20.0"));
        CHECK(entries(d / "out") == 0);
    }
    refused("[study]\nlevels = [0]\n", "give at least one level above 0 %");
    // A shape file that vanished after the config was read.
    const auto cfg = readTriaxialStudyConfig(tinyConfig(d, "[study]\nlevels = [0, 20]\n").string());
    fs::remove(d / "shapes" / "b1.stl");
    REQUIRE_THROWS_WITH(runTriaxialStudy(cfg, (d / "out").string(), false), Contains("b1.stl: cannot read shape file"));
    CHECK(!fs::exists(d / "out"));
    REQUIRE_THROWS_WITH(runTriaxialStudy(cfg, (d / "out").string(), true), Contains("no study to resume"));
}

TEST_CASE("study: the example configs parse with the levels and sizes they state", "[study][triaxial]")
{
    const std::string ex = std::string(LSGRAIN_SOURCE_DIR) + "/docs/examples/";
    const auto small = readTriaxialStudyConfig(ex + "study_small.toml");
    CHECK(small.levelsPct == std::vector<double>{0, 20, 30});
    CHECK(small.triaxial.files.size() == 12);
    CHECK(small.triaxial.copies == 4);
    CHECK(small.levelsAtOnce == 3);
    const auto big = readTriaxialStudyConfig(ex + "study_1000.toml");
    CHECK(big.levelsPct == std::vector<double>{0, 2.5, 5, 10, 20, 30});
    CHECK(big.triaxial.count == 1000);
    const auto paper = readTriaxialStudyConfig(ex + "study_paper.toml");
    CHECK(paper.triaxial.count == 15000);
    CHECK(paper.triaxial.nodes == 2000);
    CHECK(paper.triaxial.law.mode == LinearLawParams::Mode::node);
    CHECK(paper.levelsPct.size() == 6);
    const auto deg = readTriaxialStudyConfig(ex + "study_breakage.toml");
    CHECK(deg.breakage);
    CHECK(deg.triaxial.breakage);
    CHECK(deg.triaxial.breakageOptions.criterion.strength == 2e7);
    CHECK(deg.levelsPct == std::vector<double>{0, 30});
    // The reproduction on the shared real stones (where ../shared is beside the source).
    if (!fs::is_directory(std::string(LSGRAIN_SOURCE_DIR) + "/../shared/data/scans/stonepacking-3d/stones")) {
        WARN("../shared/data/scans/stonepacking-3d absent: docs/examples/study_stones.toml not parsed");
        return;
    }
    const auto stones = readTriaxialStudyConfig(ex + "study_stones.toml");
    CHECK(stones.triaxial.files.size() == 99);
    CHECK(stones.triaxial.fileScales.size() == 99);
    CHECK(stones.triaxial.periodic());
    CHECK(stones.triaxial.resolution == 50);
    CHECK(stones.seeds == std::vector<unsigned>{1, 2, 3});
    CHECK(stones.levelsPct.size() == 6);
}
