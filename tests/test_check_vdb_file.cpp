// checkVdbFile (lib/lsgrain/io/check_vdb_file.h): OpenVDB's own files, in every compression, with
// instances, half floats and other grid types, pass and read back unchanged; truncations, the
// fuzzer's findings (tests/fuzz/regressions/vdb) and hand-made corruptions are refused before
// OpenVDB 10.0's reader sees them.
#include "support.h"

#include "lsgrain/error.h"
#include "lsgrain/io/check_vdb_file.h"
#include "lsgrain/io/vdb_file.h"

#include <catch2/catch.hpp>
#include <openvdb/tools/LevelSetSphere.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using lsgrain::checkVdbFile;

namespace {

openvdb::FloatGrid::Ptr sphere(const std::string& name)
{
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.01f, openvdb::Vec3f(0.002f, 0, 0), 0.001f, 5.0f);
    g->setName(name);
    return g;
}

void write(const std::string& path, const openvdb::GridPtrVec& grids, std::uint32_t compression,
           const openvdb::MetaMap& meta = {})
{
    openvdb::io::File f(path);
    f.setCompression(compression);
    f.write(grids, meta);
    f.close();
}

std::string bytesOf(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void put(const std::string& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

// The offset of `needle` in `s`, which must occur exactly once.
std::size_t once(const std::string& s, const std::string& needle)
{
    const std::size_t at = s.find(needle);
    REQUIRE(at != std::string::npos);
    REQUIRE(s.find(needle, at + 1) == std::string::npos);
    return at;
}

template <class T>
std::string raw(const T& v)
{
    return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

TEST_CASE("checkVdbFile: OpenVDB's files in every compression pass and read back unchanged", "[io]")
{
    openvdb::initialize();
    const std::string dir = test::scratchDir("check-vdb");
    auto full = sphere("full");
    auto half = full->deepCopy();
    half->setName("half");
    half->setSaveFloatAsHalf(true);
    auto instance = full->copy();  // shares full's tree: written as an instance
    instance->setName("instance");
    auto vec = openvdb::Vec3SGrid::create(openvdb::Vec3s(0));
    vec->setName("velocity");
    vec->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec3s(1, 2, 3));
    const openvdb::GridPtrVec grids = {full, vec, half, instance};

    const std::uint32_t modes[] = {openvdb::io::COMPRESS_NONE, openvdb::io::COMPRESS_ZIP, openvdb::io::COMPRESS_ACTIVE_MASK,
                                   openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK,
                                   openvdb::io::COMPRESS_BLOSC, openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK};
    for (std::uint32_t mode : modes) {
        const std::string path = dir + "/mode" + std::to_string(mode) + ".vdb";
        write(path, grids, mode);
        INFO("compression " << mode);
        const auto entries = checkVdbFile(path);
        REQUIRE(entries.size() == 4);
        CHECK(entries[0].name == "full");
        CHECK(entries[1].name == "velocity");
        CHECK((entries[0].isFloat && !entries[1].isFloat && entries[2].isFloat && entries[3].isFloat));
        CHECK((!entries[0].halfFloat && entries[2].halfFloat));

        const auto read = lsgrain::readLevelSets(path);
        REQUIRE(read.size() == 3);  // the vector grid is not a level set
        for (const auto& g : read) {
            INFO(g->getName());
            REQUIRE(g->activeVoxelCount() == full->activeVoxelCount());
            // Exact for float; a half keeps 11 significant bits (relative 2^-11 ≈ 4.9e-4).
            const double tol = g->getName() == "half" ? 5e-4 * 0.005 : 0.0;
            auto acc = g->getConstAccessor();
            double worst = 0;
            for (auto it = full->cbeginValueOn(); it; ++it)
                worst = std::max(worst, std::abs(double(acc.getValue(it.getCoord())) - double(*it)));
            CHECK(worst <= tol);
        }
    }
}

TEST_CASE("checkVdbFile: a grid of few leaves (padded delayed-load metadata) passes", "[io]")
{
    // Under 128 leaves, OpenVDB pads the delayed-load mask to 128 bytes before blosc compresses it.
    const std::string path = test::scratchDir("check-vdb-few") + "/few.vdb";
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.004f, openvdb::Vec3f(0), 0.001f, 5.0f);
    REQUIRE(g->tree().leafCount() < 128);
    lsgrain::writeVdb(path, {g});
    REQUIRE(lsgrain::readLevelSets(path).front()->activeVoxelCount() == g->activeVoxelCount());
}

TEST_CASE("checkVdbFile: every truncation of a valid file is refused naming the file", "[io]")
{
    const std::string dir = test::scratchDir("check-vdb-cut");
    const std::string good = dir + "/good.vdb", cut = dir + "/cut.vdb";
    lsgrain::writeVdb(good, {sphere("s")});
    const std::string bytes = bytesOf(good);
    REQUIRE_NOTHROW(checkVdbFile(good));
    // Every length up to 400 bytes (header, metadata, descriptor, topology), then every 97th, then
    // the last 64: each descriptor records where its grid ends, so no prefix can pass.
    std::vector<std::size_t> lengths;
    for (std::size_t n = 0; n < 400; ++n) lengths.push_back(n);
    for (std::size_t n = 400; n + 64 < bytes.size(); n += 97) lengths.push_back(n);
    for (std::size_t n = bytes.size() - 64; n < bytes.size(); ++n) lengths.push_back(n);
    int refused = 0;
    for (std::size_t n : lengths) {
        put(cut, bytes.substr(0, n));
        try {
            checkVdbFile(cut);
        } catch (const lsgrain::Error& e) {
            refused += std::string(e.what()).find("cut.vdb") != std::string::npos;
        }
    }
    CHECK(refused == int(lengths.size()));
}

TEST_CASE("checkVdbFile: the fuzzer's findings are refused before OpenVDB reads them", "[io]")
{
    // Each file once made OpenVDB 10.0 overflow a heap buffer (bloscFromStream reading a chunk
    // before checking its size), allocate 4 GiB to 2e18 bytes, loop for minutes or load a bool
    // from a byte of 56 (docs/validation.md, "Sanitizers and fuzzing").
    const fs::path dir = fs::path(LSGRAIN_SOURCE_DIR) / "tests/fuzz/regressions/vdb";
    int files = 0;
    for (const auto& f : fs::directory_iterator(dir)) {
        INFO(f.path().filename().string());
        REQUIRE_THROWS_WITH(checkVdbFile(f.path().string()), Contains("corrupt or truncated VDB file"));
        REQUIRE_THROWS_AS(lsgrain::readLevelSets(f.path().string()), lsgrain::Error);
        ++files;
    }
    CHECK(files >= 7);
}

TEST_CASE("checkVdbFile: hand-made corruptions name what is wrong", "[io]")
{
    openvdb::initialize();
    const std::string dir = test::scratchDir("check-vdb-poke");
    const std::string good = dir + "/good.vdb", bad = dir + "/bad.vdb";
    auto g = sphere("s");
    const float tileValue = 0.0123f;  // a root tile whose bytes we can find
    g->tree().addTile(3, openvdb::Coord(40960, 0, 0), tileValue, true);
    openvdb::MetaMap meta;
    meta.insertMeta("lsgrain_tag", openvdb::StringMetadata("abcdef"));
    write(good, {g}, openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, meta);
    const std::string bytes = bytesOf(good);
    REQUIRE_NOTHROW(checkVdbFile(good));

    auto refused = [&](std::size_t at, const std::string& with) {
        std::string s = bytes;
        s.replace(at, with.size(), with);
        put(bad, s);
        try {
            checkVdbFile(bad);
        } catch (const lsgrain::Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };

    // A tile's active flag (a bool) of 2: OpenVDB loads it as a bool (undefined behaviour).
    const std::size_t tile = once(bytes, raw(openvdb::Coord(40960, 0, 0)) + raw(tileValue));
    CHECK_THAT(refused(tile + 16, std::string(1, '\2')), Contains("tile active flag of 2"));
    // A string length of 2^31 (OpenVDB allocates it before reading).
    const std::size_t tag = once(bytes, raw(std::uint32_t(11)) + "lsgrain_tag");
    CHECK_THAT(refused(tag, raw(std::uint32_t(1) << 31)), Contains("runs past the end of the file"));
    // 2^32 - 1 root tiles (OpenVDB loops over them, inserting garbage).
    CHECK_THAT(refused(tile - 8, raw(std::uint32_t(0xffffffffu))), Contains("4294967295 tiles"));
    // A tile off the root grid (origins are multiples of 4096 voxels).
    CHECK_THAT(refused(tile, raw(openvdb::Coord(40961, 0, 0))), Contains("not a root-node origin"));
    // A grid type renamed to a transform OpenVDB would read with different sizes.
    const std::size_t map = once(bytes, "UniformScaleMap");
    CHECK_THAT(refused(map, "UniformScaleMaq"), Contains("is not a linear map"));
    // The first blosc chunk: an int64 size n, then blosc's header (version 2, nbytes at +4,
    // cbytes = n at +12).
    std::size_t chunk = 0;
    std::int64_t n = 0;
    std::uint32_t nbytes = 0, cbytes = 0;
    for (std::size_t p = 0; p + 24 <= bytes.size() && !chunk; ++p) {
        std::memcpy(&n, &bytes[p], 8), std::memcpy(&nbytes, &bytes[p + 12], 4), std::memcpy(&cbytes, &bytes[p + 20], 4);
        if (n > 16 && n < 100000 && bytes[p + 8] == 2 && cbytes == std::uint64_t(n) && nbytes > 0 && nbytes <= 4 * 32768) chunk = p;
    }
    REQUIRE(chunk > 0);
    // Marked uncompressed with more bytes than the node holds: OpenVDB 10.0 read them into the
    // node's buffer before comparing (the heap overflow fuzz_vdb found).
    CHECK_THAT(refused(chunk, raw(-std::int64_t(nbytes + 4096))), Contains("an uncompressed chunk of"));
    // A blosc header that promises more than the node holds.
    CHECK_THAT(refused(chunk + 12, raw(nbytes + 4)), Contains("blosc chunk whose header disagrees"));
    // A newer file format than OpenVDB 10 reads.
    CHECK_THAT(refused(8, raw(std::uint32_t(225))), Contains("file format 225"));
}
