#include "lsgrain/micro/contact_snapshot.h"

#include "lsgrain/dem/simulation.h"
#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

namespace lsgrain {
namespace {

constexpr char kMagic[8] = {'l', 's', 'g', 'c', 'o', 'n', 't', 'c'};
constexpr int kDoubles = 21;  // point, normal, fn, ft, branch, ra, rb

struct Header {
    std::int32_t version, stage, bodies, reserved;
    std::int64_t step, count;
    double time, eps1, box[3];
};

}  // namespace

ContactSnapshot contactSnapshot(const Simulation& sim, const Eigen::Vector3d& box, int stage, double eps1)
{
    ContactSnapshot s;
    s.time = sim.time(), s.step = sim.steps(), s.stage = stage, s.eps1 = eps1, s.box = box;
    s.bodies = int(sim.bodies().size());
    s.contacts.reserve(sim.contacts().size());
    for (const ContactRecord& r : sim.contacts()) {
        ContactSample c;
        c.a = r.a, c.b = r.b, c.sliding = r.sliding, c.point = r.point, c.normal = r.normal, c.fn = r.fn, c.ft = r.ft;
        const Eigen::Vector3d& xa = sim.bodies()[std::size_t(r.a)].x;
        const Eigen::Vector3d xb = !r.withWall() ? Eigen::Vector3d(sim.bodies()[std::size_t(r.b)].x + r.shift) : r.point;  // b's image in a periodic cell
        c.branch = xb - xa, c.ra = r.point - xa, c.rb = r.point - xb;
        s.contacts.push_back(c);
    }
    return s;
}

void writeContactSnapshot(const ContactSnapshot& s, const std::string& path)
{
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath(), std::ios::binary);
        Header h{kContactSnapshotVersion, s.stage, s.bodies, 0, s.step, std::int64_t(s.contacts.size()), s.time, s.eps1, {s.box.x(), s.box.y(), s.box.z()}};
        f.write(kMagic, sizeof kMagic);
        f.write(reinterpret_cast<const char*>(&h), sizeof h);
        for (const ContactSample& c : s.contacts) {
            const std::int32_t ints[3] = {c.a, c.b, c.sliding ? 1 : 0};
            f.write(reinterpret_cast<const char*>(ints), sizeof ints);
            for (const Eigen::Vector3d* v : {&c.point, &c.normal, &c.fn, &c.ft, &c.branch, &c.ra, &c.rb})
                f.write(reinterpret_cast<const char*>(v->data()), 3 * sizeof(double));
        }
        out.close(f);
    }
    out.commit();
}

void writeContactSnapshotCsv(const ContactSnapshot& s, const std::string& path)
{
    AtomicFile out(path);
    {
        std::FILE* f = std::fopen(out.tempPath().c_str(), "w");
        if (!f) throw Error(path + ": cannot write");
        std::fprintf(f, "# time_s=%.17g step=%ld stage=%d eps1=%.17g box_m=%.17g %.17g %.17g bodies=%d\n", s.time, s.step, s.stage, s.eps1,
                     s.box.x(), s.box.y(), s.box.z(), s.bodies);
        std::fprintf(f, "a,b,sliding,x_m,y_m,z_m,nx,ny,nz,fnx_N,fny_N,fnz_N,ftx_N,fty_N,ftz_N,branchx_m,branchy_m,branchz_m,"
                        "rax_m,ray_m,raz_m,rbx_m,rby_m,rbz_m\n");
        for (const ContactSample& c : s.contacts) {
            std::fprintf(f, "%d,%d,%d", c.a, c.b, c.sliding ? 1 : 0);
            for (const Eigen::Vector3d* v : {&c.point, &c.normal, &c.fn, &c.ft, &c.branch, &c.ra, &c.rb})
                std::fprintf(f, ",%.9g,%.9g,%.9g", v->x(), v->y(), v->z());
            std::fputc('\n', f);
        }
        out.close(f);
    }
    out.commit();
}

ContactSnapshot readContactSnapshot(const std::string& path)
{
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f) throw Error(path + ": cannot open");
    const std::int64_t size = f.tellg();
    f.seekg(0);
    char magic[8] = {};
    Header h{};
    f.read(magic, sizeof magic);
    if (!f || std::string(magic, 8) != std::string(kMagic, 8)) throw Error(path + ": not an lsgrain contact snapshot");
    f.read(reinterpret_cast<char*>(&h), sizeof h);
    if (!f) throw Error(path + ": truncated header");
    if (h.version != kContactSnapshotVersion)
        throw Error(path + ": contact snapshot format version " + std::to_string(h.version) + ", this build reads version " +
                    std::to_string(kContactSnapshotVersion));
    const std::int64_t record = 3 * 4 + kDoubles * 8, expected = std::int64_t(sizeof magic + sizeof h) + h.count * record;
    if (h.count < 0 || h.bodies < 0 || size < expected)
        throw Error(path + ": truncated (" + std::to_string(size) + " bytes, " + std::to_string(h.count) + " contacts need " +
                    std::to_string(expected) + ")");
    if (size > expected) throw Error(path + ": " + std::to_string(size - expected) + " unexpected bytes after the last contact");
    ContactSnapshot s;
    s.time = h.time, s.step = h.step, s.stage = h.stage, s.eps1 = h.eps1, s.box = {h.box[0], h.box[1], h.box[2]}, s.bodies = h.bodies;
    if (!(s.box.minCoeff() > 0) || !std::isfinite(s.box.prod())) throw Error(path + ": the box is not a positive size");
    s.contacts.resize(std::size_t(h.count));
    for (ContactSample& c : s.contacts) {
        std::int32_t ints[3];
        f.read(reinterpret_cast<char*>(ints), sizeof ints);
        c.a = ints[0], c.b = ints[1], c.sliding = ints[2] != 0;
        for (Eigen::Vector3d* v : {&c.point, &c.normal, &c.fn, &c.ft, &c.branch, &c.ra, &c.rb}) f.read(reinterpret_cast<char*>(v->data()), 3 * sizeof(double));
        if (c.a < 0 || c.a >= s.bodies || c.b >= s.bodies) throw Error(path + ": contact names a body outside 0.." + std::to_string(s.bodies - 1));
    }
    if (!f) throw Error(path + ": truncated");
    return s;
}

}  // namespace lsgrain
