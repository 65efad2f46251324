// Simulation::save / load (checkpoints) and setFriction.
#include "lsgrain/dem/simulation.h"

#include "lsgrain/error.h"

#include <cmath>
#include <istream>
#include <ostream>

namespace lsgrain {
namespace {

constexpr std::uint64_t kMagic = 0x6c73677261696e31ull;  // "lsgrain1"
constexpr std::uint32_t kVersion = 1;

// Plain fixed-size data (doubles, ints, Eigen fixed-size vectors and quaternions) copied as bytes.
struct Out {
    std::ostream& s;
    template <class T>
    void pod(const T& v)
    {
        s.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
    template <class T>
    void vec(const std::vector<T>& v)
    {
        pod(std::uint64_t(v.size()));
        if (!v.empty()) s.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
    }
};

struct In {
    std::istream& s;
    template <class T>
    void pod(T& v)
    {
        s.read(reinterpret_cast<char*>(&v), sizeof v);
        if (!s) throw Error("simulation state: truncated");
    }
    template <class T>
    void vec(std::vector<T>& v, std::uint64_t limit = 1ull << 32)
    {
        std::uint64_t n = 0;
        pod(n);
        if (n > limit) throw Error("simulation state: corrupt (a list of " + std::to_string(n) + " entries)");
        v.resize(std::size_t(n));
        if (n) s.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
        if (!s) throw Error("simulation state: truncated");
    }
};

}  // namespace

void Simulation::setFriction(double mu)
{
    if (!(mu >= 0 && std::isfinite(mu))) throw Error("simulation: friction must be >= 0");
    o_.friction = mu;
}

void Simulation::save(std::ostream& os) const
{
    Out o{os};
    o.pod(kMagic), o.pod(kVersion);
    o.pod(steps_), o.pod(time_), o.pod(dt_), o.pod(margin_), o.pod(elastic_), o.pod(o_.friction);
    o.pod(std::uint8_t(started_)), o.pod(std::uint8_t(forcesValid_));
    o.pod(broad_.skin()), o.pod(broad_.rebuilds());
    o.vec(broad_.buildPositions()), o.vec(broad_.pairs());
    o.vec(bodies_), o.vec(walls_), o.vec(wallPoint0_), o.vec(wallNormal0_);
    o.vec(F_), o.vec(T_), o.vec(stiffness_), o.vec(records_);
    o.pod(std::uint64_t(contacts_.size()));
    for (const Contact& c : contacts_) {
        o.pod(c.a), o.pod(c.b), o.vec(c.nearA), o.vec(c.nearB), o.pod(c.xa0), o.pod(c.xb0), o.pod(c.qa0), o.pod(c.qb0);
        o.pod(std::uint8_t(c.nearValid)), o.pod(std::uint8_t(c.firstIsMaster)), o.pod(c.history);
    }
    o.pod(kMagic);
    if (!os) throw Error("simulation state: write failed");
}

void Simulation::load(std::istream& is)
{
    In i{is};
    std::uint64_t magic = 0;
    std::uint32_t version = 0;
    i.pod(magic);
    if (magic != kMagic) throw Error("simulation state: not an lsgrain checkpoint");
    i.pod(version);
    if (version != kVersion) throw Error("simulation state: format version " + std::to_string(version) + ", this build reads " + std::to_string(kVersion));
    std::uint8_t started = 0, valid = 0;
    double skin = 0;
    long rebuilds = 0;
    i.pod(steps_), i.pod(time_), i.pod(dt_), i.pod(margin_), i.pod(elastic_), i.pod(o_.friction);
    i.pod(started), i.pod(valid), i.pod(skin), i.pod(rebuilds);
    std::vector<Eigen::Vector3d> x0;
    std::vector<std::pair<int, int>> pairs;
    i.vec(x0), i.vec(pairs);
    broad_ = BroadPhase(skin);
    broad_.restore(std::move(x0), std::move(pairs), rebuilds);
    i.vec(bodies_), i.vec(walls_), i.vec(wallPoint0_), i.vec(wallNormal0_);
    i.vec(F_), i.vec(T_), i.vec(stiffness_), i.vec(records_);
    for (const Body& b : bodies_)
        if (b.shape < 0 || b.shape >= int(shapes_.size())) throw Error("simulation state: a body's shape is not in this shape library");
    std::uint64_t n = 0;
    i.pod(n);
    if (n > (1ull << 32)) throw Error("simulation state: corrupt contact count");
    contacts_.assign(std::size_t(n), Contact{});
    for (Contact& c : contacts_) {
        std::uint8_t nv = 0, fm = 1;
        i.pod(c.a), i.pod(c.b), i.vec(c.nearA), i.vec(c.nearB), i.pod(c.xa0), i.pod(c.xb0), i.pod(c.qa0), i.pod(c.qb0);
        i.pod(nv), i.pod(fm), i.pod(c.history);
        c.nearValid = nv != 0, c.firstIsMaster = fm != 0;
        if (c.a < 0 || c.a >= int(bodies_.size()) || c.b >= int(bodies_.size()) || -1 - c.b >= int(walls_.size()))
            throw Error("simulation state: corrupt contact list");
    }
    i.pod(magic);
    if (magic != kMagic) throw Error("simulation state: truncated or corrupt (no end mark)");
    started_ = started != 0, forcesValid_ = valid != 0;
}

}  // namespace lsgrain
