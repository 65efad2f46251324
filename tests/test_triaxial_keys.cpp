// Every config key is used or refused: for each key of the parser's own table
// (triaxialConfigKeys(), triaxialStudyKeys()) a config with that key changed gives another
// effective config (the values the run uses) or is refused; short real runs show the damping
// keys change the time series; values that make a run meaningless are refused with their key;
// tables taken from defaults are named; the effective config reads back to itself.
#include "dem_support.h"
#include "support.h"
#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/study/triaxial_study_config.h"
#include "lsgrain/triaxial/effective_config.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

/// A config as tables of `key = TOML value` lines.
using Tables = std::map<std::string, std::map<std::string, std::string>>;

std::string toml(const Tables& t)
{
    std::string s;
    for (const auto& [table, keys] : t) {
        s += "[" + table + "]\n";
        for (const auto& [k, v] : keys) s += k + " = " + v + "\n";
    }
    return s;
}

/// The effective config of `text`, or "refused: MESSAGE".
std::string effective(const std::string& text, const std::string& name)
{
    try {
        return effectiveConfigToml(readTriaxialConfigText(text, name));
    } catch (const Error& e) {
        return std::string("refused: ") + e.what();
    }
}

/// A changed value for each key, with what the key needs around it (another mode, .vdb files).
struct Change {
    std::string value;
    Tables context;
};

std::map<std::string, Change> changes()
{
    const Tables vdb{{"shapes", {{"files", "[\"a.vdb\"]"}}}};
    const Tables traction{{"contact", {{"mode", "\"traction\""}, {"kn_area", "1e9"}}}};
    const Tables breaks{{"breakage", {{"enabled", "true"}}}};
    return {
        {"shapes.files", {"[\"b.stl\"]", {}}},       {"shapes.grid", {"\"A20.0\"", vdb}},
        {"shapes.set", {"\"s.csv\"", {}}},  // (refused beside shapes.files: tests/test_shape_set.cpp reads sets)
        {"shapes.copies", {"3", {}}},                {"shapes.count", {"5", {}}},
        {"shapes.scale", {"2.0", {}}},               {"shapes.density", {"2600.0", {}}},
        {"shapes.nodes", {"500", {}}},               {"shapes.resolution", {"40", {}}},
        {"shapes.units", {"\"mm\"", {}}},            {"contact.mode", {"\"deepest\"", {}}},
        {"contact.kn", {"1e7", {}}},                 {"contact.ks", {"1e6", {}}},
        {"contact.kn_area", {"2e9", traction}},      {"contact.ks_area", {"5e8", traction}},
        {"contact.damping_ratio", {"0.3", {}}},      {"contact.restitution", {"0.5", {}}},
        {"contact.friction", {"0.3", {}}},           {"contact.wall_friction", {"0.2", {}}},
        {"specimen.solid_fraction", {"0.05", {}}},   {"specimen.seed", {"7", {}}},
        {"boundary.kind", {"\"periodic\"", {}}},
        {"isotropic.stress", {"2e5", {}}},           {"isotropic.tolerance", {"0.02", {}}},
        {"isotropic.kinetic_ratio", {"1e-8", {}}},   {"isotropic.max_steps", {"1000", {}}},
        {"shear.strain_rate", {"0.005", {}}},        {"shear.axial_strain", {"0.3", {}}},
        {"servo.alpha", {"0.1", {}}},                {"servo.max_speed", {"0.1", {}}},
        {"integration.time_step_factor", {"0.1", {}}}, {"integration.local_damping", {"0.3", {}}},
        {"integration.density_scaling", {"10.0", {}}}, {"output.every", {"500", {}}},
        {"output.vtk_every", {"100", {}}},           {"output.checkpoint_every", {"1000", {}}},
        {"output.contacts_every", {"200", {}}},
        {"breakage.enabled", {"true", {}}},          {"breakage.strength", {"5e6", breaks}},
        {"breakage.reference_diameter", {"0.03", breaks}}, {"breakage.weibull_modulus", {"5.0", breaks}},
        {"breakage.seed", {"7", breaks}},            {"breakage.min_fragment_diameter", {"0.01", breaks}},
        {"breakage.check_every", {"10", breaks}},
    };
}

Tables merged(Tables a, const Tables& b)
{
    for (const auto& [t, keys] : b)
        for (const auto& [k, v] : keys) a[t][k] = v;
    return a;
}

/// Level-set spheres for short real runs (8 of radius 10 mm, deepest law).
std::string sphereRun(const fs::path& d, const std::string& contact)
{
    auto g = test::sphereGrid(0.01, 10);
    g->setName("sphere");
    writeVdb((d / "sphere.vdb").string(), {g});
    return "[shapes]\nfiles = [\"sphere.vdb\"]\ncopies = 8\nnodes = 200\n[contact]\nmode = \"deepest\"\n" + contact +
           "\n[specimen]\nsolid_fraction = 0.15\n[isotropic]\nmax_steps = 3000\n[servo]\nmax_speed = 0.5\n"
           "[integration]\nlocal_damping = 0.0\ndensity_scaling = 100.0\n[output]\nevery = 50\n";
}

/// timeseries.csv of a run of `text` stopped by isotropic.max_steps.
std::string timeSeries(const fs::path& d, const std::string& name, const std::string& text)
{
    const TriaxialConfig c = readTriaxialConfigText(text, (d / (name + ".toml")).string());
    fs::remove_all(d / name);
    TriaxialRun run(c, (d / name).string(), false);
    CHECK_THROWS_WITH(run.run(), Catch::Contains("did not settle"));
    return test::readFile((d / name / "timeseries.csv").string());
}

}  // namespace

TEST_CASE("every triaxial config key changes the effective config or is refused", "[triaxial][config]")
{
    const std::string name = (fs::path(test::scratchDir("triaxial-keys")) / "c.toml").string();
    const Tables base{{"shapes", {{"files", "[\"a.stl\"]"}}}};
    const auto all = changes();
    int keys = 0, differ = 0;
    for (const auto& section : triaxialConfigKeys())
        for (const auto& key : section.keys) {
            const std::string full = section.name + "." + key;
            INFO(full);
            ++keys;
            const auto it = all.find(full);
            REQUIRE(it != all.end());  // a key the parser accepts and this test does not change fails here
            const Tables before = merged(base, it->second.context);
            Tables after = before;
            after[section.name][key] = it->second.value;
            const std::string a = effective(toml(before), name), b = effective(toml(after), name);
            REQUIRE(a.rfind("refused", 0) != 0);  // the context itself is valid
            CHECK(a.find(key) != std::string::npos);  // the effective config names every key
            CHECK(b.find("unknown key") == std::string::npos);
            CHECK(a != b);
            differ += a != b;
            // It reads back as a config giving itself.
            if (b.rfind("refused", 0) != 0) CHECK(effective(b, name) == b);
        }
    CHECK(all.size() == std::size_t(keys));  // no change for a key the parser no longer has
    CHECK(differ == keys);
}

TEST_CASE("values the run would not use are refused with their key", "[triaxial][config]")
{
    const std::string name = (fs::path(test::scratchDir("triaxial-keys")) / "c.toml").string();
    const std::string stl = "[shapes]\nfiles = [\"a.stl\"]\n";
    auto msg = [&](const std::string& text) { return effective(text, name); };
    // restitution = 0 was taken as unset (the run of restitution 1); both damping keys: one dropped.
    CHECK_THAT(msg(stl + "[contact]\nrestitution = 0.0\n"), Catch::Contains("c.toml: contact.restitution: must lie in (0, 1], got 0"));
    CHECK_THAT(msg(stl + "[contact]\nrestitution = 0.5\ndamping_ratio = 0.2\n"), Catch::Contains("contact.damping_ratio: give contact.restitution or"));
    CHECK_THAT(msg(stl + "[contact]\nrestitution = 0.000001\n"), Catch::Contains("contact.restitution: must be at least"));  // node mode: d^2 contact
    CHECK_THAT(msg(stl + "[contact]\nkn_area = 1e9\n"), Catch::Contains("contact.kn_area: applies to mode = \"traction\" only"));
    CHECK_THAT(msg(stl + "[contact]\nmode = \"traction\"\nkn_area = 1e9\nks = 1e6\n"), Catch::Contains("contact.ks: does not apply"));
    CHECK_THAT(msg(stl + "copies = 2\ncount = 9\n"), Catch::Contains("shapes.count: give shapes.count"));
    CHECK_THAT(msg(stl + "grid = \"A00.0\"\n"), Catch::Contains("shapes.grid: names a grid of .vdb files"));
    CHECK_THAT(msg("[shapes]\nfiles = [\"a.vdb\"]\nunits = \"mm\"\n"), Catch::Contains("shapes.units: applies to meshes"));
    CHECK_THAT(msg("[shapes]\nfiles = [\"a.vdb\"]\nresolution = 30\n"), Catch::Contains("shapes.resolution: applies to meshes"));
    // Meaningless runs: no tangential stiffness, a shear of nothing; a density the shapes refuse, named by its key.
    CHECK_THAT(msg(stl + "[contact]\nks = 0.0\n"), Catch::Contains("contact.ks: must lie in (0, "));
    CHECK_THAT(msg(stl + "[contact]\nmode = \"traction\"\nkn_area = 1e9\nks_area = 0.0\n"), Catch::Contains("contact.ks_area: must lie in (0, "));
    CHECK_THAT(msg(stl + "[shear]\naxial_strain = 0.0\n"), Catch::Contains("shear.axial_strain: must lie in (0, 0.9], got 0"));
    CHECK_THAT(msg(stl + "[integration]\ndensity_scaling = 1e12\n"),
               Catch::Contains("integration.density_scaling: shapes.density x density_scaling = 2.7e+15 kg/m^3 must lie below 1e+12"));
}

TEST_CASE("the damping keys change a real run", "[triaxial][config]")
{
    const fs::path d = test::scratchDir("triaxial-keys-runs");
    // Independent of the effective config: the time series of short compressions with contacts.
    const std::string e05 = timeSeries(d, "e05", sphereRun(d, "restitution = 0.5"));
    const std::string e10 = timeSeries(d, "e10", sphereRun(d, "restitution = 1.0"));
    const std::string z00 = timeSeries(d, "z00", sphereRun(d, "damping_ratio = 0.0"));
    const std::string z05 = timeSeries(d, "z05", sphereRun(d, "damping_ratio = 0.5"));
    CHECK(std::count(e05.begin(), e05.end(), '\n') > 20);
    CHECK(e05 != e10);
    CHECK(z00 != z05);
    CHECK(e10 == z00);  // restitution 1 is no damping: the same run, bit for bit
    CHECK_THROWS_WITH(readTriaxialConfigText(sphereRun(d, "restitution = 0.0"), (d / "e0.toml").string()),
                      Catch::Contains("contact.restitution: must lie in (0, 1]"));
}

TEST_CASE("tables taken from defaults are named once, and the effective config is in the run folder", "[triaxial][config]")
{
    const fs::path d = test::scratchDir("triaxial-keys-defaults");
    std::string text = sphereRun(d, "restitution = 0.5");
    TriaxialConfig c = readTriaxialConfigText(text, (d / "c.toml").string());
    CHECK(c.defaultedSections == std::vector<std::string>{"shear"});
    text = "[shapes]\nfiles = [\"sphere.vdb\"]\ncopies = 8\nnodes = 200\n[specimen]\nsolid_fraction = 0.15\n";
    c = readTriaxialConfigText(text, (d / "c.toml").string());
    CHECK(c.defaultedSections == std::vector<std::string>{"contact", "isotropic", "shear", "servo", "integration", "output"});
    std::vector<std::string> warnings;
    Callbacks cb;
    cb.warn = [&](const std::string& w) { warnings.push_back(w); };
    fs::remove_all(d / "run");
    TriaxialRun run(c, (d / "run").string(), false, cb);
    int named = 0;
    for (const auto& w : warnings)
        named += w.find("c.toml: [contact], [isotropic], [shear], [servo], [integration], [output] not in the file: taken from defaults") != std::string::npos;
    CHECK(named == 1);
    const std::string eff = test::readFile((d / "run" / "effective_config.toml").string());
    CHECK(eff == effectiveConfigToml(c));
    CHECK_THAT(eff, Catch::Contains("[servo]\nalpha = 0.05\nmax_speed = 0.05\n"));
    const auto j = nlohmann::json::parse(test::readFile((d / "run" / "summary.json").string()));
    CHECK(j["config"]["servo"]["alpha"] == 0.05);
    CHECK(j["config"]["shapes"]["copies"] == 8);
    CHECK(j["config"]["sections_from_defaults"].size() == 6);
    CHECK(j["config"]["contact"]["damping_ratio"] == 0.0);
}

TEST_CASE("every study key changes the study's effective config or is refused", "[triaxial][config][study]")
{
    const fs::path d = test::scratchDir("triaxial-keys-study");
    fs::create_directories(d / "abraded");
    const std::string triaxial = "[shapes]\nfiles = [\"a.stl\"]\n";
    const std::map<std::string, std::string> change{{"levels", "[0, 10]"}, {"abrasion", "\"abraded\""}, {"cfl", "0.1"},
                                                    {"redistance_every", "3"}, {"levels_at_once", "2"},
                                                    {"breakage", "true"}, {"seeds", "[4, 5]"}};  // (breakage refused: [breakage] is not enabled)
    auto study = [&](const std::string& text) {
        std::ofstream(d / "s.toml") << text;
        try {
            return effectiveStudyConfigToml(readTriaxialStudyConfig((d / "s.toml").string()));
        } catch (const Error& e) {
            return std::string("refused: ") + e.what();
        }
    };
    const std::string base = study(triaxial + "[study]\nlevels = [0, 20]\n");
    REQUIRE(base.rfind("refused", 0) != 0);
    for (const auto& key : triaxialStudyKeys()) {
        INFO(key);
        REQUIRE(change.count(key) == 1);
        CHECK(base.find(key) != std::string::npos);
        std::string text = triaxial + "[study]\n" + (key == "levels" ? "" : "levels = [0, 20]\n") + key + " = " + change.at(key) + "\n";
        const std::string other = study(text);
        CHECK(other.find("unknown key") == std::string::npos);
        CHECK(other != base);
        if (other.rfind("refused", 0) != 0) CHECK(study(other) == other);  // reads back to itself
    }
    CHECK(change.size() == triaxialStudyKeys().size());
    // Refused before anything runs: a shear short of the critical state, a grid the study replaces,
    // Firey settings when nothing is abraded.
    CHECK_THAT(study(triaxial + "[shear]\naxial_strain = 0.3\n"), Catch::Contains("s.toml: shear.axial_strain: a study needs at least 0.4"));
    CHECK_THAT(study("[shapes]\nfiles = [\"a.vdb\"]\ngrid = \"A00.0\"\n"), Catch::Contains("shapes.grid: the study names each level's grid"));
    CHECK_THAT(study(triaxial + "[study]\nabrasion = \"abraded\"\ncfl = 0.2\n"), Catch::Contains("study.cfl: applies when the study abrades"));
}
