// Resume over damaged outputs: the checkpoint records each output's length and checksum; a
// resume refuses (one line, nothing changed) when one is shorter, missing or differs, and otherwise
// cuts the outputs back and writes the uninterrupted run's bytes, file for file. The checkpoint's
// bytes are a function of the state alone (no padding, no uninitialised memory), and an older
// checkpoint format is refused with a line saying so.
#include "dem_support.h"
#include "support.h"
#include "lsgrain/error.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tbb/global_control.h>

using namespace lsgrain;
namespace fs = std::filesystem;

namespace {

/// 8 level-set spheres, a short shear with contact snapshots through it.
TriaxialConfig smallRun(const fs::path& dir)
{
    auto g = test::sphereGrid(0.01, 10);
    g->setName("sphere");
    writeVdb((dir / "sphere.vdb").string(), {g});
    TriaxialConfig c;
    c.path = (dir / "small.toml").string();
    c.files = {(dir / "sphere.vdb").string()};
    c.copies = 8, c.nodes = 200, c.density = 2700, c.densityScaling = 100;
    c.law.mode = LinearLawParams::Mode::deepest;
    c.law.restitution = 0.5;
    c.solidFraction = 0.15, c.servoMaxSpeed = 0.2, c.localDamping = 0.3, c.kineticRatio = 1e-8, c.stressTolerance = 0.02;
    c.strainRate = 0.05, c.axialStrain = 0.03;
    c.outputEvery = 100, c.checkpointEvery = 1000, c.contactsEvery = 500;
    return c;
}

/// Every file under `dir` (relative name -> bytes).
std::map<std::string, std::string> files(const fs::path& dir)
{
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::readFile(e.path().string());
    return out;
}

/// Fills freed heap blocks of many sizes with 0xA5: memory a struct's padding may come from next.
void dirtyHeap()
{
    std::vector<void*> blocks;
    for (std::size_t n = 16; n < (1u << 22); n += n / 4 + 8) {
        void* p = std::malloc(n);
        std::memset(p, 0xA5, n);
        blocks.push_back(p);
    }
    for (void* p : blocks) std::free(p);
}

/// The message of a resume of `dir`, "" when it is accepted.
std::string resumeMessage(const TriaxialConfig& c, const fs::path& dir)
{
    try {
        TriaxialRun r(c, dir.string(), true);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("triaxial resume: damaged outputs are refused, a killed run's extra outputs cut back to the uninterrupted bytes", "[triaxial][checkpoint]")
{
    const fs::path d = test::scratchDir("triaxial-outputs");
    const TriaxialConfig c = smallRun(d);
    {
        TriaxialRun whole(c, (d / "whole").string(), false);
        whole.run();
    }
    // A kill in the shear 750 steps after a checkpoint: a stop there (which checkpoints) with the
    // checkpoint of 750 steps before put back, so rows, snapshots and a .pvd come after it.
    long stoppedAt = 0, savedAt = 0;
    const fs::path cp = d / "part" / "checkpoint.bin", saved = d / "saved.bin";
    {
        TriaxialRun part(c, (d / "part").string(), false);
        Callbacks cb;
        cb.stop = [&] {
            const long n = part.simulation().steps();
            if (part.status().stage == TriaxialStage::Shear && savedAt == 0 && n % 1000 == 0)  // the checkpoint of step n is written
                fs::copy_file(cp, saved, fs::copy_options::overwrite_existing), savedAt = n;
            return savedAt > 0 && (stoppedAt = n) % 1000 == 750;
        };
        REQUIRE_THROWS_AS(part.run(cb), Interrupted);
    }
    REQUIRE(savedAt > 0);
    REQUIRE(stoppedAt == savedAt + 750);
    fs::copy_file(saved, cp, fs::copy_options::overwrite_existing);
    // Each damage is refused in one line naming the file, and changes nothing.
    struct Damage {
        std::string file, expect;
        std::function<void(const fs::path&)> apply;
    };
    auto cut = [](std::uintmax_t n) { return [n](const fs::path& p) { fs::resize_file(p, n); }; };
    const std::vector<Damage> damages{
        {"timeseries.csv", "timeseries.csv: 10 bytes, the checkpoint recorded", cut(10)},
        {"micro.csv", "micro.csv: its first", [](const fs::path& p) { std::fstream(p, std::ios::in | std::ios::out).seekp(30).put('#'); }},
        {"contacts/contacts_0000001000.bin", "contacts_0000001000.bin: 100 bytes, the checkpoint recorded", cut(100)},
        {"contacts/contacts_0000001000.csv", "contacts_0000001000.csv: missing", [](const fs::path& p) { fs::remove(p); }},
        {"vtk/bodies_000001.vtp", "bodies_000001.vtp: differs", [](const fs::path& p) { std::fstream(p, std::ios::in | std::ios::out).seekp(200).put('#'); }},
    };
    for (const auto& dmg : damages) {
        INFO(dmg.file);
        const fs::path copy = d / "damaged";
        fs::remove_all(copy);
        fs::copy(d / "part", copy, fs::copy_options::recursive);
        REQUIRE(fs::exists(copy / dmg.file));
        dmg.apply(copy / dmg.file);
        const auto before = files(copy);
        const std::string m = resumeMessage(c, copy);
        CHECK_THAT(m, Catch::Contains(dmg.expect) && Catch::Contains("without --resume"));
        CHECK(m.find('\n') == std::string::npos);
        CHECK(files(copy) == before);
    }
    // What a killed run leaves after its checkpoint (rows, snapshots, a rewritten .pvd), and more of
    // it: cut back, and the resumed run's folder is the uninterrupted one's, byte for byte.
    std::ofstream(d / "part" / "timeseries.csv", std::ios::app) << "99,999999,1,garbage\n";
    std::ofstream(d / "part" / "vtk" / "bodies.pvd") << "not the collection";
    std::ofstream(d / "part" / "contacts" / "contacts_0099999999.bin") << "stray";
    {
        TriaxialRun resumed(c, (d / "part").string(), true);
        resumed.run();
    }
    const auto a = files(d / "whole"), b = files(d / "part");
    std::vector<std::string> differ;
    for (const auto& [name, bytes] : a)
        if (!b.count(name) || b.at(name) != bytes) differ.push_back(name);
    for (const auto& [name, bytes] : b)
        if (!a.count(name)) differ.push_back(name + " (only in the resumed run)");
    std::printf("resume over damaged outputs: stopped at step %ld; %zu files, %zu differ%s%s\n", stoppedAt, a.size(), differ.size(),
                differ.empty() ? "" : ", first ", differ.empty() ? "" : differ[0].c_str());
    CHECK(a.size() > 20);
    CHECK(differ.empty());  // checkpoint.bin, summary.json and effective_config.toml included
}

TEST_CASE("triaxial checkpoint: the same state gives the same bytes; older formats are refused", "[triaxial][checkpoint]")
{
    const fs::path d = test::scratchDir("triaxial-checkpoint-bytes");
    TriaxialConfig c = smallRun(d);
    c.axialStrain = 0.005;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        TriaxialRun r(c, (d / "a").string(), false);
        r.run();
    }
    dirtyHeap();
    {
        tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
        TriaxialRun r(c, (d / "b").string(), false);
        r.run();
    }
    const std::string a = test::readFile((d / "a" / "checkpoint.bin").string()), b = test::readFile((d / "b" / "checkpoint.bin").string());
    int bytes = 0;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) bytes += a[k] != b[k];
    std::printf("checkpoint.bin of two identical runs (1 and 2 threads): %zu bytes, %d differ\n", a.size(), bytes);
    CHECK(a.size() == b.size());
    CHECK(bytes == 0);
    // A checkpoint of the previous format (structs copied whole): refused with a line saying so.
    std::string old = a;
    std::memcpy(&old[0], "30irtgsl", 8);  // "lsgtri03" as the little-endian u64 it was written as
    std::ofstream(d / "a" / "checkpoint.bin", std::ios::binary) << old;
    CHECK_THAT(resumeMessage(c, d / "a"), Catch::Contains("checkpoint.bin: written by an older lsgrain (checkpoint format lsgtri03") &&
                                              Catch::Contains("run again without --resume"));
}
