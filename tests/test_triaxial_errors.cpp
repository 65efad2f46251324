// Triaxial set-up and resume errors: every failing check runs before the run folder
// exists; the checkpoint carries a checksum and the config it ran (a changed friction is refused,
// a changed output cadence is not); flipped bytes are refused; the config's body count is bounded.
#include "dem_support.h"
#include "support.h"
#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/triaxial/checkpoint_guard.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return test::scratchDir("triaxial-errors-" + name); }

std::string readAll(const fs::path& p) { return test::readFile(p.string()); }

/// 8 level-set spheres of radius 10 mm in a loose box: a few hundred steps take well under a second.
TriaxialConfig tinyConfig(const fs::path& dir)
{
    auto g = test::sphereGrid(0.01, 10);
    g->setName("sphere");
    writeVdb((dir / "sphere.vdb").string(), {g});
    TriaxialConfig c;
    c.path = (dir / "tiny.toml").string();  // named in the resume errors
    c.files = {(dir / "sphere.vdb").string()};
    c.copies = 8, c.nodes = 200, c.density = 2700 * 100.0;
    c.law.mode = LinearLawParams::Mode::deepest;
    c.law.restitution = 0.5;
    c.solidFraction = 0.15, c.servoMaxSpeed = 0.2, c.localDamping = 0.3;
    c.outputEvery = 100, c.checkpointEvery = 1000;
    return c;
}

/// The error message of f(), "" when it does not throw.
template <class F>
std::string message(F&& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

bool oneLine(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

}  // namespace

TEST_CASE("triaxial set-up: every failing check runs before the run folder exists", "[triaxial]")
{
    const fs::path d = scratch("setup");
    const TriaxialConfig c = tinyConfig(d);
    const std::string run = (d / "run").string();
    auto refused = [&](const TriaxialConfig& cc, const std::string& what, const Callbacks& cb = {}, const TriaxialSetup& s = {}) {
        const std::string m = message([&] { TriaxialRun r(cc, run, false, cb, s); });
        INFO(m);
        CHECK(oneLine(m));
        CHECK(m.find(what) != std::string::npos);
        CHECK_FALSE(fs::exists(run));  // not even an empty folder, nor header-only CSVs
    };
    TriaxialConfig unstable = c;
    unstable.timeStepFactor = 1.9;  // above 2/omega of a sphere (1.07 sqrt(m/k))
    refused(unstable, "stability limit");
    TriaxialSetup small;
    small.availableMemoryBytes = 1e6;  // 1 MB
    refused(c, "only 1 MB of memory is available", {}, small);
    TriaxialConfig tiny = c;
    tiny.scale = 1e-4;  // 1 mm voxels -> 0.1 um: OpenVDB's "Non-zero scale values required"
    refused(tiny, "sphere.vdb: shapes.scale = 0.0001 gives voxels of 1e-07 m");
    Callbacks stop;  // a stop (the CLI's Ctrl-C) while placing: Interrupted, not an Error, and nothing written
    stop.stop = [] { return true; };
    CHECK_THROWS_AS(TriaxialRun(c, run, false, stop), Interrupted);
    CHECK_THROWS_WITH(TriaxialRun(c, run, false, stop), "interrupted while placing the specimen: nothing written");
    CHECK_FALSE(std::is_base_of<Error, Interrupted>::value);  // a `catch (const Error&)` does not swallow a stop
    CHECK_FALSE(fs::exists(run));

    // The run folder: a file, or under a file; a folder whose `contacts` is a file (a filesystem error while writing).
    std::ofstream(d / "file") << "x";
    CHECK(message([&] { TriaxialRun r(c, (d / "file").string(), false); }) == (d / "file").string() + ": exists and is not a folder (the run folder)");
    CHECK(message([&] { TriaxialRun r(c, (d / "file" / "sub").string(), false); }).find("file is not a folder") != std::string::npos);
    CHECK(readAll(d / "file") == "x");
    fs::create_directories(d / "taken");
    std::ofstream(d / "taken" / "contacts") << "x";
    const std::string m = message([&] { TriaxialRun r(c, (d / "taken").string(), false); });
    CHECK(oneLine(m));
    CHECK(m.find((d / "taken" / "contacts").string()) != std::string::npos);
    CHECK_FALSE(fs::exists(d / "taken" / "timeseries.csv"));

    // std::bad_alloc and filesystem errors in the set-up and the run come as one-line Errors naming what
    // and where (here thrown by the callbacks, as the allocation or the writer would).
    Callbacks oom;
    oom.progress = [](const Progress&) { throw std::bad_alloc(); };
    refused(c, run + ": out of memory while placing 8 bodies", oom);
    TriaxialSetup fsErr;
    fsErr.estimate = [&](const TriaxialEstimate&) {
        throw fs::filesystem_error("write", fs::path(run) / "x", std::make_error_code(std::errc::no_space_on_device));
    };
    refused(c, run + "/x: No space left on device", {}, fsErr);
    {
        TriaxialRun r(c, run, false);
        Callbacks ioErr, oomRun;
        ioErr.progress = [&](const Progress&) {
            throw fs::filesystem_error("append", fs::path(run) / "timeseries.csv", std::make_error_code(std::errc::io_error));
        };
        oomRun.progress = [](const Progress&) { throw std::bad_alloc(); };
        const std::string w = message([&] { r.run(ioErr); });
        CHECK(w == run + "/timeseries.csv: Input/output error");
        const std::string o = message([&] { r.run(oomRun); });
        CHECK(o.find(run + ": out of memory at step ") == 0);
    }
    fs::remove_all(run);

    // The estimate and the placement progress reach the caller; the run then starts.
    TriaxialSetup seen;
    TriaxialEstimate est;
    std::size_t placed = 0;
    seen.estimate = [&](const TriaxialEstimate& e) { est = e; };
    std::size_t total = 0;
    Callbacks placing;
    placing.progress = [&](const Progress& p) {
        CHECK(p.stage == "placing");
        CHECK(p.unit == "bodies");
        placed = std::size_t(p.done), total = std::size_t(p.total);
    };
    TriaxialRun ok(c, run, false, placing, seen);
    CHECK(est.bodies == 8);
    CHECK(est.memoryBytes() > 1e6);
    CHECK(est.dt == Approx(ok.simulation().dt()).epsilon(1e-12));
    CHECK(est.shearSteps > 0);
    CHECK(placed == 8);
    CHECK(total == 8);
    CHECK(describe(est).find("8 bodies: ~") == 0);
}

TEST_CASE("triaxial config: count, copies and a folder given as the config", "[triaxial]")
{
    const fs::path d = scratch("config");
    auto parse = [&](const std::string& toml) {
        std::ofstream(d / "c.toml") << "[shapes]\nfiles = [\"a.stl\", \"b.stl\"]\n" << toml;
        return message([&] { readTriaxialConfig((d / "c.toml").string()); });
    };
    CHECK(parse("count = 0\n").find("c.toml: shapes.count: must lie in [1, 1000000], got 0") != std::string::npos);
    CHECK(parse("count = 10000000\n").find("shapes.count: must lie in [1, 1000000]") != std::string::npos);
    CHECK(parse("count = 1e7\n").find("shapes.count: must be an integer") != std::string::npos);
    CHECK(parse("count = -3\n").find("shapes.count: must lie in") != std::string::npos);
    CHECK(parse("copies = 600000\n").find("shapes.copies: 2 shapes x 600000 copies is above the maximum of 1000000 bodies") != std::string::npos);
    // Both: one would be dropped, so the config is refused.
    CHECK(parse("count = 1000000\ncopies = 600000\n").find("shapes.count: give shapes.count (bodies in all) or shapes.copies") != std::string::npos);
    CHECK(parse("count = 1000000\n").empty());
    CHECK(readTriaxialConfig((d / "c.toml").string()).path == (d / "c.toml").string());
    CHECK(message([&] { readTriaxialConfig(d.string()); }) == d.string() + ": is a directory, not a TOML config");
}

TEST_CASE("triaxial resume: the checkpoint's checksum and config are checked before use", "[triaxial]")
{
    const fs::path d = scratch("resume");
    TriaxialConfig c = tinyConfig(d);
    const std::string part = (d / "part").string(), cp = part + "/checkpoint.bin";
    auto stopAt = [](const TriaxialRun& r, long n) {
        Callbacks cb;
        cb.stop = [&r, n] { return r.simulation().steps() == n; };
        return cb;
    };
    {
        TriaxialRun whole(c, (d / "whole").string(), false);
        REQUIRE_THROWS_AS(whole.run(stopAt(whole, 600)), Interrupted);
    }
    {
        TriaxialRun p(c, part, false);
        REQUIRE_THROWS_AS(p.run(stopAt(p, 300)), Interrupted);
    }
    const std::string good = readAll(cp), csv = readAll(part + "/timeseries.csv");
    REQUIRE(good.size() > 4000);

    // A changed friction is refused, naming the config, the checkpoint and the key; the run folder is untouched.
    TriaxialConfig changed = c;
    changed.friction = 0.9;
    std::string m = message([&] { TriaxialRun r(changed, part, true); });
    INFO(m);
    CHECK(oneLine(m));
    CHECK(m.find(c.path + ": differs from the run in " + cp + " on contact.friction 0.9 (the run has 0.5)") == 0);
    changed = c;
    changed.law.kn *= 2, changed.seed = 7;
    m = message([&] { TriaxialRun r(changed, part, true); });
    CHECK(m.find("contact.kn 8e+06 (the run has 4e+06)") != std::string::npos);
    CHECK(m.find("specimen.seed 7 (the run has 1)") != std::string::npos);
    CHECK(readAll(cp) == good);
    CHECK(readAll(part + "/timeseries.csv") == csv);

    // Flipped bytes anywhere (header, config block, run state, simulation state, the end) are refused.
    for (const std::size_t at : {std::size_t(3), std::size_t(10), std::size_t(20), std::size_t(40), std::size_t(200), good.size() / 2,
                                 good.size() - 64, good.size() - 1}) {
        std::string bad = good;
        for (std::size_t k = 0; k < 64 && at + k < bad.size(); ++k) bad[at + k] = char(bad[at + k] ^ 0x5a);
        std::ofstream(cp, std::ios::binary | std::ios::trunc) << bad;
        m = message([&] { TriaxialRun r(c, part, true); });
        INFO("flipped at " << at << ": " << m);
        CHECK(oneLine(m));
        CHECK(m.find(cp + ": ") == 0);
        CHECK((m.find("corrupt") != std::string::npos || m.find("not a triaxial checkpoint of this version") != std::string::npos));
        CHECK(readAll(part + "/timeseries.csv") == csv);
    }
    std::ofstream(cp, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() - 100);
    CHECK(message([&] { TriaxialRun r(c, part, true); }).find(cp + ": corrupt or truncated") == 0);
    std::string old = good;  // an older format ("lsgtri02", no checksum; the u64 mark's low byte is its last letter)
    old[0] = '2';
    std::ofstream(cp, std::ios::binary | std::ios::trunc) << old;
    CHECK(message([&] { TriaxialRun r(c, part, true); }) ==
          cp + ": written by an older lsgrain (checkpoint format lsgtri02, this build reads lsgtri04): run again without --resume");
    old[7] = '2';  // no mark of any version
    std::ofstream(cp, std::ios::binary | std::ios::trunc) << old;
    CHECK(message([&] { TriaxialRun r(c, part, true); }) == cp + ": not a triaxial checkpoint of this version");

    // The unmodified file resumes, with a changed output cadence and end strain (free keys), bit-identically.
    std::ofstream(cp, std::ios::binary | std::ios::trunc) << good;
    TriaxialConfig cadence = c;
    cadence.outputEvery = 50, cadence.checkpointEvery = 500, cadence.axialStrain = 0.3, cadence.maxCompressionSteps = 10000;
    {
        TriaxialRun r(cadence, part, true);
        CHECK(r.simulation().steps() == 300);
    }
    TriaxialRun r(c, part, true);
    REQUIRE_THROWS_AS(r.run(stopAt(r, 600)), Interrupted);
    TriaxialRun whole(c, (d / "whole").string(), true);
    const auto& a = whole.simulation().bodies();
    const auto& b = r.simulation().bodies();
    REQUIRE(a.size() == b.size());
    bool same = true;
    for (std::size_t i = 0; i < a.size(); ++i) same = same && a[i].x == b[i].x && a[i].v == b[i].v && a[i].q.coeffs() == b[i].q.coeffs();
    CHECK(same);
    CHECK(readAll(d / "whole" / "timeseries.csv") == readAll(part + "/timeseries.csv"));
}

TEST_CASE("triaxial checkpoint config text: canonical values, free keys left out", "[triaxial]")
{
    TriaxialConfig a, b;
    a.files = b.files = {"/x/a.vdb"};
    b.outputEvery = 7, b.vtkEvery = 3, b.checkpointEvery = 9, b.contactsEvery = 2, b.axialStrain = 0.1, b.maxCompressionSteps = 5;
    b.path = "elsewhere.toml";
    CHECK(resumeConfigText(a) == resumeConfigText(b));
    b.friction = 0.9;
    CHECK(resumeConfigText(a) != resumeConfigText(b));
    CHECK(resumeConfigText(b).find("contact.friction = 0.90000000000000002\n") != std::string::npos);
    CHECK(fnv1a64("a", 1) == 0xaf63dc4c8601ec8cull);  // the FNV-1a 64 test vector
}
