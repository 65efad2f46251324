// Regressions from the fuzz targets (tests/fuzz; docs/validation.md, "Sanitizers and fuzzing"):
// inputs that once crashed, hit undefined behaviour or asked for huge allocations now give a
// clean lsgrain::Error. Each test names the finding it replays.
#include "dem_support.h"
#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"

#include <catch2/catch.hpp>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace lsgrain;

namespace {

// The simulation of tests/fuzz/fuzz_common.cpp (same shapes, law and options), so that the
// fuzzer's inputs in tests/fuzz/regressions/checkpoint replay here; with bodies: two spheres on
// a wall, in contact after 200 steps.
std::unique_ptr<Simulation> smallRun(bool bodies)
{
    static const std::vector<std::shared_ptr<const Shape>> shapes = {test::shapeOf(*test::sphereGrid(0.010, 8), 100),
                                                                     test::shapeOf(*test::sphereGrid(0.008, 8), 100)};
    LinearLawParams p;
    p.kn = 1e5;
    SimulationOptions o;
    o.friction = 0.5;
    o.gravity = Eigen::Vector3d(0, 0, -9.81);
    auto sim = std::make_unique<Simulation>(shapes, std::make_shared<LinearContactLaw>(p), o);
    if (bodies) {
        Body a, b;
        a.shape = 0, a.x = Eigen::Vector3d(0, 0, 0.0099);
        b.shape = 1, b.x = Eigen::Vector3d(0.0175, 0, 0.0079), b.v = Eigen::Vector3d(-0.01, 0, 0);
        sim->addBody(a), sim->addBody(b);
        Wall w;
        w.friction = 0.3, w.area = 1e-3;
        sim->addWall(w);
        sim->run(200);
    }
    return sim;
}

std::string saved(const Simulation& s)
{
    std::ostringstream o;
    s.save(o);
    return o.str();
}

// Loads `bytes` into a fresh simulation and takes two steps; the error message, "" for none.
std::string loadAndStep(const std::string& bytes)
{
    auto sim = smallRun(false);
    std::istringstream in(bytes);
    try {
        sim->load(in);
        sim->step();
        sim->step();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// The offset of an object's bytes in a checkpoint (it must occur once), to corrupt it there.
template <class T>
std::size_t find(const std::string& s, const T& v)
{
    const std::string bytes(reinterpret_cast<const char*>(&v), sizeof v);
    const std::size_t at = s.find(bytes);
    REQUIRE(at != std::string::npos);
    REQUIRE(s.find(bytes, at + 1) == std::string::npos);
    return at;
}

template <class T>
void poke(std::string& s, std::size_t at, const T& v)
{
    std::memcpy(&s[at], &v, sizeof v);
}

}  // namespace

TEST_CASE("fuzz regressions: a checkpoint of a run loads and continues as before", "[fuzz]")
{
    auto run = smallRun(true);
    const std::string good = saved(*run);
    auto copy = smallRun(false);
    std::istringstream in(good);
    copy->load(in);
    run->step(), copy->step();
    CHECK(copy->bodies()[1].x == run->bodies()[1].x);  // bit-identical
    CHECK(loadAndStep(good).empty());
}

TEST_CASE("fuzz regressions: corrupt checkpoints are refused, not run", "[fuzz]")
{
    auto run = smallRun(true);
    const std::string good = saved(*run);
    REQUIRE(!run->contacts().empty());
    std::string s;

    // A list count beyond the data: was a 48 GiB allocation (bad_alloc, or an OOM under ASan).
    s = good;
    poke(s, 8 + 4 + 6 * 8 + 2 + 8 + 8, std::uint64_t(1) << 31);  // the broad phase's position count
    CHECK_THAT(loadAndStep(s), Catch::Contains("truncated"));

    // A velocity of 1e91 m/s (fuzz_checkpoint: body_position_1e89.bin): was float-to-int overflow
    // in the broad phase's cell index one step later.
    s = good;
    poke(s, find(s, run->bodies()[0].v), Eigen::Vector3d(0, 0, 6.5e91));
    CHECK_THAT(loadAndStep(s), Catch::Contains("corrupt (a body's state)"));

    // A stored force of 1e298 N (force_4e298.bin): the same overflow through the first kick.
    s = good;
    poke(s, find(s, run->force(0)), Eigen::Vector3d(-4.7e298, 0, 0));
    CHECK_THAT(loadAndStep(s), Catch::Contains("corrupt (forces)"));

    // A sliding flag that is neither 0 nor 1: reading it as bool was undefined behaviour.
    s = good;
    const ContactRecord& r = run->contacts()[0];
    // (Records are written field by field; up to the flag the packed offsets are the struct's.)
    poke(s, find(s, r.fn) - offsetof(ContactRecord, fn) + offsetof(ContactRecord, sliding), std::uint8_t(2));
    CHECK_THAT(loadAndStep(s), Catch::Contains("corrupt (a flag reads 2)"));

    // A contact with a body that does not exist.
    s = good;
    poke(s, find(s, r.fn) - offsetof(ContactRecord, fn) + offsetof(ContactRecord, a), 7);
    CHECK_THAT(loadAndStep(s), Catch::Contains("corrupt"));
}

TEST_CASE("fuzz regressions: every saved fuzz_checkpoint input is refused or runs cleanly", "[fuzz]")
{
    const std::filesystem::path dir = std::filesystem::path(LSGRAIN_SOURCE_DIR) / "tests/fuzz/regressions/checkpoint";
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        std::ifstream f(e.path(), std::ios::binary);
        std::stringstream bytes;
        bytes << f.rdbuf();
        INFO(e.path().filename().string());
        CHECK_NOTHROW(loadAndStep(bytes.str()));  // an lsgrain::Error is caught there; anything else fails
        ++n;
    }
    CHECK(n >= 2);
}
