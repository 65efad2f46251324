// Every library writer when the file cannot be written in full (a full disk, a quota): an injected
// failure, RLIMIT_FSIZE, which makes write(2) past the limit fail with EFBIG as ENOSPC would on a
// full disk, for any user on any file system (tests/cli/disk_full.sh does the real full tmpfs). Each
// writer must throw lsgrain::Error naming the target, keep the previous file byte for byte and
// leave no temporary; with the limit lifted the same call writes a file larger than the limit.
#include "support.h"

#include "lsgrain/io/atomic_file.h"
#include "lsgrain/io/ply_scalars.h"
#include "lsgrain/io/text_file.h"
#include "lsgrain/io/vdb_file.h"
#include "lsgrain/io/vtp_file.h"
#include "lsgrain/mesh/save_mesh.h"
#include "lsgrain/micro/contact_snapshot.h"
#include "lsgrain/triaxial/checkpoint_guard.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <openvdb/tools/LevelSetSphere.h>
#include <sys/resource.h>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

constexpr rlim_t kWriteLimitBytes = 4096;  // every output below is larger

/// Lowers this process's file-size limit for its lifetime (SIGXFSZ ignored: write gives EFBIG).
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        getrlimit(RLIMIT_FSIZE, &old_);
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit l = old_;
        l.rlim_cur = bytes;
        REQUIRE(setrlimit(RLIMIT_FSIZE, &l) == 0);
    }
    ~FileSizeLimit()
    {
        setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, oldHandler_);
    }

private:
    rlimit old_{};
    void (*oldHandler_)(int) = SIG_DFL;
};

/// The writer fails under the limit (an error naming `target`, the previous file kept, nothing else
/// in the folder), then succeeds without it.
void checkWriter(const std::string& label, const std::function<void(const std::string&)>& write, const std::string& ext)
{
    INFO(label);
    const fs::path dir = test::scratchDir("write-failures-" + label);
    const std::string target = (dir / ("out" + ext)).string();
    const std::string previous = "a previous " + label + " file\n";
    std::ofstream(target, std::ios::binary) << previous;
    {
        FileSizeLimit limit(kWriteLimitBytes);
        REQUIRE_THROWS_WITH(write(target), Contains(target + ": cannot write") && Contains("File too large"));
    }
    CHECK(test::readFile(target) == previous);
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // no temporary left
    write(target);
    CHECK(fs::file_size(target) > kWriteLimitBytes);
}

lsgrain::Mesh testMesh() { return test::scaled(test::icosphere(3), {0.02, 0.02, 0.02}); }

lsgrain::ContactSnapshot testSnapshot()
{
    lsgrain::ContactSnapshot s;
    s.box = {0.1, 0.1, 0.1}, s.bodies = 200;
    for (int k = 0; k < 100; ++k) {
        lsgrain::ContactSample c;
        c.a = k, c.b = k + 1, c.point = {1e-3 * k, 0, 0}, c.normal = {0, 0, 1}, c.fn = {0, 0, 1.0 + k};
        s.contacts.push_back(c);
    }
    return s;
}

}  // namespace

TEST_CASE("a writer that cannot write in full throws, keeps the previous file and leaves no temporary", "[write-failures]")
{
    const lsgrain::Mesh mesh = testMesh();
    REQUIRE(mesh.vertices.size() > 500);
    checkWriter("text", [](const std::string& p) { lsgrain::writeTextFile(p, std::string(3 * kWriteLimitBytes, 'x')); }, ".csv");
    checkWriter("vdb", [](const std::string& p) {
        auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.01f, openvdb::Vec3f(0, 0, 0), 0.0005f, 3.0f);
        lsgrain::writeVdb(p, {g});
    }, ".vdb");
    for (const char* ext : {".stl", ".ply", ".obj"})
        checkWriter(std::string("mesh") + ext, [&](const std::string& p) { lsgrain::saveMesh(mesh, p); }, ext);
    checkWriter("ply with scalars", [&](const std::string& p) {
        lsgrain::writePlyWithScalars(p, mesh, {{"r_a", std::vector<double>(mesh.vertices.size(), 1e-3)}}, "r_a");
    }, ".ply");
    checkWriter("vtp", [&](const std::string& p) {
        lsgrain::VtpFile f;
        std::vector<double> xyz;
        for (const auto& v : mesh.vertices) xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
        f.points(std::move(xyz));
        std::vector<std::int64_t> conn, offs;
        for (const auto& t : mesh.triangles) conn.insert(conn.end(), {t[0], t[1], t[2]}), offs.push_back(std::int64_t(conn.size()));
        f.polys(std::move(conn), std::move(offs));
        f.write(p);
    }, ".vtp");
    checkWriter("pvd", [](const std::string& p) {
        std::vector<std::pair<double, std::string>> entries;
        for (int k = 0; k < 100; ++k) entries.emplace_back(0.001 * k, "bodies_" + std::to_string(k) + ".vtp");
        lsgrain::writePvd(p, entries);
    }, ".pvd");
    const lsgrain::ContactSnapshot snap = testSnapshot();
    checkWriter("contact snapshot", [&](const std::string& p) { lsgrain::writeContactSnapshot(snap, p); }, ".bin");
    checkWriter("contact snapshot csv", [&](const std::string& p) { lsgrain::writeContactSnapshotCsv(snap, p); }, ".csv");
    checkWriter("checkpoint", [](const std::string& p) {
        lsgrain::writeTriaxialCheckpoint(p, lsgrain::TriaxialConfig{}, [](std::ostream& os) {
            const std::string state(3 * kWriteLimitBytes, 's');
            os.write(state.data(), std::streamsize(state.size()));
        });
    }, ".bin");
}

TEST_CASE("AtomicFile::commit refuses a temporary shorter than what was written", "[write-failures]")
{
    const fs::path dir = test::scratchDir("write-failures-short");
    const std::string target = (dir / "out.txt").string();
    std::ofstream(target) << "previous\n";
    lsgrain::AtomicFile out(target);
    out.write("twelve bytes");
    fs::resize_file(out.tempPath(), 5);  // as if the file system lost the tail
    REQUIRE_THROWS_WITH(out.commit(), Contains(target + ": cannot write (5 of 12 bytes on disk)"));
    CHECK(test::readFile(target) == "previous\n");
}
