// Simulation::save / load (checkpoints) and setFriction.
#include "lsgrain/dem/simulation.h"
#include "lsgrain/dem/contact_side.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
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
    // Grows in chunks as the bytes arrive: a corrupt count fails as truncated, not as a huge allocation.
    template <class T>
    void vec(std::vector<T>& v, std::uint64_t limit = 1ull << 32)
    {
        std::uint64_t n = 0;
        pod(n);
        if (n > limit) throw Error("simulation state: corrupt (a list of " + std::to_string(n) + " entries)");
        v.clear();
        const std::size_t chunk = std::max<std::size_t>(1, (1u << 20) / sizeof(T));
        while (v.size() < n) {
            const std::size_t old = v.size(), k = std::min<std::size_t>(std::size_t(n) - old, chunk);
            v.resize(old + k);
            s.read(reinterpret_cast<char*>(v.data() + old), std::streamsize(k * sizeof(T)));
            if (!s) throw Error("simulation state: truncated");
        }
    }
};

bool finiteVector(const Eigen::Vector3d& v) { return v.allFinite(); }
bool unit(const Eigen::Quaterniond& q) { return q.coeffs().allFinite() && std::abs(q.norm() - 1) <= 1e-6; }
// A bool read as bytes: only 0 and 1 are values (anything else is undefined behaviour to use).
bool validBool(const bool& b)
{
    unsigned char c = 0;
    std::memcpy(&c, &b, 1);
    return c <= 1;
}
[[noreturn]] void corrupt(const std::string& what) { throw Error("simulation state: corrupt (" + what + ")"); }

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
    contacts_.clear();  // grown as read, like vec()
    for (std::uint64_t k = 0; k < n; ++k) {
        Contact& c = contacts_.emplace_back();
        std::uint8_t nv = 0, fm = 1;
        i.pod(c.a), i.pod(c.b), i.vec(c.nearA), i.vec(c.nearB), i.pod(c.xa0), i.pod(c.xb0), i.pod(c.qa0), i.pod(c.qb0);
        i.pod(nv), i.pod(fm), i.pod(c.history);
        c.nearValid = nv != 0, c.firstIsMaster = fm != 0;
        if (c.a < 0 || c.a >= int(bodies_.size()) || c.b >= int(bodies_.size()) || wallOfSide(c.b) >= int(walls_.size()))
            throw Error("simulation state: corrupt contact list");
    }
    i.pod(magic);
    if (magic != kMagic) throw Error("simulation state: truncated or corrupt (no end mark)");
    started_ = started != 0, forcesValid_ = valid != 0;
    // What step() relies on and a saved run always satisfies (fuzz_checkpoint found these).
    const int nb = int(bodies_.size()), nw = int(walls_.size());
    if (steps_ < 0 || !(time_ >= 0 && std::isfinite(time_)) || !(dt_ >= 0 && std::isfinite(dt_)) || (started_ && dt_ == 0))
        corrupt("clock");
    if (!(margin_ >= 0 && std::isfinite(margin_)) || (started_ && margin_ == 0) || !std::isfinite(elastic_) ||
        !(o_.friction >= 0 && std::isfinite(o_.friction)))
        corrupt("parameters");
    // Bounds no run reaches: within 1e5 bounding radii of the origin (the broad phase's integer
    // cells), dt within the stability limit, no body or wall moving a bounding radius per step.
    double rMax = 0;
    for (const auto& sh : shapes_) rMax = std::max(rMax, sh->boundingRadius());
    const double far = 1e5 * rMax;
    double dt = dt_;  // the step the next step() takes
    if (!bodies_.empty()) {  // validateStart's stability limit, with room for bodies added since
        double aMin = 1e300, wMax = 0;
        for (const Body& b : bodies_)
            for (const auto& nd : shape(b.shape).nodes()) aMin = std::min(aMin, nd.area);
        const double k = law_->minimumStiffness(aMin);
        for (const Body& b : bodies_) {
            const Shape& sh = shape(b.shape);
            wMax = std::max(wMax, std::sqrt(k * (1 / sh.mass() + sh.boundingRadius() * sh.boundingRadius() / sh.principalInertia().minCoeff())));
        }
        if (!(dt_ <= 10 * 2 / wMax)) corrupt("time step far above the stability limit");
        if (dt == 0) dt = 2 / wMax;
    }
    for (const Body& b : bodies_)
        if (!finiteVector(b.x) || !finiteVector(b.v) || !finiteVector(b.w) || !unit(b.q) || b.x.norm() > far || b.v.norm() * dt > rMax ||
            b.w.norm() * dt > 1)
            corrupt("a body's state");
    for (const Wall& w : walls_)
        if (!finiteVector(w.point) || !finiteVector(w.velocity) || !finiteVector(w.normal) || std::abs(w.normal.norm() - 1) > 1e-9 ||
            !(w.friction >= 0 && std::isfinite(w.friction)) || !(w.area >= 0 && std::isfinite(w.area)) || w.point.norm() > far ||
            w.velocity.norm() * dt > rMax)
            corrupt("a wall");
    for (const auto& x : broad_.buildPositions())
        if (!finiteVector(x)) corrupt("broad phase");
    for (const auto& [a, b] : broad_.pairs())
        if (a < 0 || a >= b || b >= nb) corrupt("broad-phase pair list");
    if (forcesValid_ && (F_.size() != bodies_.size() || T_.size() != bodies_.size() || stiffness_.size() != bodies_.size()))
        corrupt("force lists");
    for (std::size_t k = 0; forcesValid_ && k < bodies_.size(); ++k) {  // nor pushing one that far
        const Shape& sh = shape(bodies_[k].shape);
        if (!finiteVector(F_[k]) || !finiteVector(T_[k]) || !(stiffness_[k] >= 0 && std::isfinite(stiffness_[k])) ||
            F_[k].norm() * dt * dt > sh.mass() * rMax || T_[k].norm() * dt * dt > sh.principalInertia().minCoeff())
            corrupt("forces");
    }
    for (const Wall& w : walls_)
        if (!finiteVector(w.force) || !(w.stiffness >= 0 && std::isfinite(w.stiffness)) || w.contacts < 0) corrupt("a wall's forces");
    for (const ContactRecord& r : records_)
        if (r.a < 0 || r.a >= nb || r.b >= nb || wallOfSide(r.b) >= nw || !validBool(r.sliding)) corrupt("contact records");
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
        const Contact& c = contacts_[k];
        if (k > 0 && !(std::make_pair(contacts_[k - 1].a, contacts_[k - 1].b) < std::make_pair(c.a, c.b))) corrupt("contact order");
        const std::size_t nodesA = shape(bodies_[std::size_t(c.a)].shape).nodes().size(),
                          nodesB = !isWallSide(c.b) ? shape(bodies_[std::size_t(c.b)].shape).nodes().size() : 0;
        for (const NearNode& m : c.nearA)
            if (m.index >= nodesA) corrupt("a contact's node list");
        for (const NearNode& m : c.nearB)
            if (m.index >= nodesB) corrupt("a contact's node list");
        if ((c.nearValid && (!finiteVector(c.xa0) || !finiteVector(c.xb0) || !unit(c.qa0) || (!isWallSide(c.b) && !unit(c.qb0)))) ||
            !finiteVector(c.history.shear) || !validBool(c.history.sliding))
            corrupt("a contact's history");
    }
}

}  // namespace lsgrain
