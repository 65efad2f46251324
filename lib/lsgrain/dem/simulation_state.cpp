// Simulation::save / load (checkpoints) and setFriction.
#include "lsgrain/dem/simulation.h"
#include "lsgrain/dem/contact_side.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>

namespace lsgrain {
namespace {

constexpr std::uint64_t kMagic = 0x6c73677261696e31ull;  // "lsgrain1"
// 2: every record field by field, no padding (1 copied structs whole, padding bytes and all).
// 3: the periodic cell, the bodies' image counts, contact images and record shifts.
constexpr std::uint32_t kVersion = 3;

// Field by field, little-endian as this machine stores them: the bytes are a function of the
// values alone (a struct copied whole would carry its padding, whatever memory held).
struct Out {
    std::ostream& s;
    std::string buf;
    template <class T>
    std::enable_if_t<std::is_arithmetic_v<T>> put(T v)
    {
        char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        buf.append(b, sizeof v);
        if (buf.size() >= (1u << 20)) flush();
    }
    void put(bool v) { put(std::uint8_t(v)); }
    void put(const Eigen::Vector3d& v) { put(v.x()), put(v.y()), put(v.z()); }
    void put(const Eigen::Quaterniond& q) { put(q.x()), put(q.y()), put(q.z()), put(q.w()); }
    void put(const Eigen::Vector3i& v) { put(v.x()), put(v.y()), put(v.z()); }
    void put(const Eigen::Matrix3d& m)
    {
        for (int k = 0; k < 9; ++k) put(m.data()[k]);
    }
    void put(const PeriodicPair& p) { put(p.i), put(p.j), put(p.n); }
    void put(const std::pair<int, int>& p) { put(p.first), put(p.second); }
    void put(const Body& b) { put(b.shape), put(b.x), put(b.q), put(b.v), put(b.w); }
    void put(const Wall& w)
    {
        put(w.point), put(w.normal), put(w.velocity), put(w.friction), put(w.area), put(w.force), put(w.contacts), put(w.stiffness);
    }
    void put(const ContactRecord& r)
    {
        put(r.a), put(r.b), put(r.point), put(r.normal), put(r.fn), put(r.ft), put(r.overlap), put(r.nodes), put(r.nodesA), put(r.sliding);
        put(r.shift);
    }
    void put(const NearNode& n) { put(n.index), put(n.gap); }
    void put(const ContactHistory& h) { put(h.shear), put(h.sliding); }
    template <class T>
    void put(const std::vector<T>& v)
    {
        put(std::uint64_t(v.size()));
        for (const T& e : v) put(e);
    }
    void flush()
    {
        s.write(buf.data(), std::streamsize(buf.size()));
        buf.clear();
    }
};

struct In {
    std::istream& s;
    template <class T>
    std::enable_if_t<std::is_arithmetic_v<T>> get(T& v)
    {
        char b[sizeof v];
        s.read(b, sizeof v);
        if (!s) throw Error("simulation state: truncated");
        std::memcpy(&v, b, sizeof v);
    }
    void get(bool& v)  // only 0 and 1 are values
    {
        std::uint8_t c = 0;
        get(c);
        if (c > 1) throw Error("simulation state: corrupt (a flag reads " + std::to_string(int(c)) + ")");
        v = c != 0;
    }
    void get(Eigen::Vector3d& v) { get(v.x()), get(v.y()), get(v.z()); }
    void get(Eigen::Quaterniond& q) { get(q.x()), get(q.y()), get(q.z()), get(q.w()); }
    void get(Eigen::Vector3i& v) { get(v.x()), get(v.y()), get(v.z()); }
    void get(Eigen::Matrix3d& m)
    {
        for (int k = 0; k < 9; ++k) get(m.data()[k]);
    }
    void get(PeriodicPair& p) { get(p.i), get(p.j), get(p.n); }
    void get(std::pair<int, int>& p) { get(p.first), get(p.second); }
    void get(Body& b) { get(b.shape), get(b.x), get(b.q), get(b.v), get(b.w); }
    void get(Wall& w)
    {
        get(w.point), get(w.normal), get(w.velocity), get(w.friction), get(w.area), get(w.force), get(w.contacts), get(w.stiffness);
    }
    void get(ContactRecord& r)
    {
        get(r.a), get(r.b), get(r.point), get(r.normal), get(r.fn), get(r.ft), get(r.overlap), get(r.nodes), get(r.nodesA), get(r.sliding);
        get(r.shift);
    }
    void get(NearNode& n) { get(n.index), get(n.gap); }
    void get(ContactHistory& h) { get(h.shear), get(h.sliding); }
    // Grows as the entries arrive: a corrupt count fails as truncated, not as a huge allocation.
    template <class T>
    void get(std::vector<T>& v, std::uint64_t limit = 1ull << 32)
    {
        std::uint64_t n = 0;
        get(n);
        if (n > limit) throw Error("simulation state: corrupt (a list of " + std::to_string(n) + " entries)");
        v.clear();
        for (std::uint64_t k = 0; k < n; ++k) get(v.emplace_back());
    }
};

bool finiteVector(const Eigen::Vector3d& v) { return v.allFinite(); }
bool unit(const Eigen::Quaterniond& q) { return q.coeffs().allFinite() && std::abs(q.norm() - 1) <= 1e-6; }
[[noreturn]] void corrupt(const std::string& what) { throw Error("simulation state: corrupt (" + what + ")"); }

}  // namespace

void Simulation::setFriction(double mu)
{
    if (!(mu >= 0 && std::isfinite(mu))) throw Error("simulation: friction must be >= 0");
    o_.friction = mu;
}

void Simulation::save(std::ostream& os) const
{
    Out o{os, {}};
    o.put(kMagic), o.put(kVersion);
    o.put(steps_), o.put(time_), o.put(dt_), o.put(margin_), o.put(elastic_), o.put(o_.friction);
    o.put(started_), o.put(forcesValid_);
    o.put(broad_.skin()), o.put(broad_.rebuilds());
    o.put(broad_.buildPositions()), o.put(broad_.pairs());
    o.put(bodies_), o.put(walls_), o.put(wallPoint0_), o.put(wallNormal0_);
    o.put(F_), o.put(T_), o.put(stiffness_), o.put(records_);
    o.put(std::uint64_t(contacts_.size()));
    for (const Contact& c : contacts_) {
        o.put(c.a), o.put(c.b), o.put(c.nearA), o.put(c.nearB), o.put(c.xa0), o.put(c.xb0), o.put(c.qa0), o.put(c.qb0);
        o.put(c.nearValid), o.put(c.firstIsMaster), o.put(c.history), o.put(c.n);
    }
    o.put(periodic_);
    if (periodic_) {
        o.put(cell_.H), o.put(cell_.origin), o.put(cell_.velocityGradient), o.put(images_), o.put(modulus_);
        o.put(pbroad_.skin()), o.put(pbroad_.rebuilds()), o.put(pbroad_.buildFractions()), o.put(pbroad_.buildCell()), o.put(pbroad_.pairs());
    }
    o.put(kMagic);
    o.flush();
    if (!os) throw Error("simulation state: write failed");
}

void Simulation::load(std::istream& is)
{
    In i{is};
    std::uint64_t magic = 0;
    std::uint32_t version = 0;
    i.get(magic);
    if (magic != kMagic) throw Error("simulation state: not an lsgrain checkpoint");
    i.get(version);
    if (version != kVersion) throw Error("simulation state: format version " + std::to_string(version) + ", this build reads " + std::to_string(kVersion));
    bool started = false, valid = false;
    double skin = 0;
    long rebuilds = 0;
    i.get(steps_), i.get(time_), i.get(dt_), i.get(margin_), i.get(elastic_), i.get(o_.friction);
    i.get(started), i.get(valid), i.get(skin), i.get(rebuilds);
    std::vector<Eigen::Vector3d> x0;
    std::vector<std::pair<int, int>> pairs;
    i.get(x0), i.get(pairs);
    broad_ = BroadPhase(skin);
    broad_.restore(std::move(x0), std::move(pairs), rebuilds);
    i.get(bodies_), i.get(walls_), i.get(wallPoint0_), i.get(wallNormal0_);
    i.get(F_), i.get(T_), i.get(stiffness_), i.get(records_);
    for (const Body& b : bodies_)
        if (b.shape < 0 || b.shape >= int(shapes_.size())) throw Error("simulation state: a body's shape is not in this shape library");
    std::uint64_t n = 0;
    i.get(n);
    if (n > (1ull << 32)) throw Error("simulation state: corrupt contact count");
    contacts_.clear();  // grown as read, like vec()
    for (std::uint64_t k = 0; k < n; ++k) {
        Contact& c = contacts_.emplace_back();
        i.get(c.a), i.get(c.b), i.get(c.nearA), i.get(c.nearB), i.get(c.xa0), i.get(c.xb0), i.get(c.qa0), i.get(c.qb0);
        i.get(c.nearValid), i.get(c.firstIsMaster), i.get(c.history), i.get(c.n);
        if (c.a < 0 || c.a >= int(bodies_.size()) || c.b >= int(bodies_.size()) || wallOfSide(c.b) >= int(walls_.size()))
            throw Error("simulation state: corrupt contact list");
    }
    i.get(periodic_);
    images_.assign(bodies_.size(), Eigen::Vector3i::Zero());
    if (periodic_) {
        double pskin = 0;
        long prebuilds = 0;
        std::vector<Eigen::Vector3d> s0;
        Eigen::Matrix3d H0;
        std::vector<PeriodicPair> ppairs;
        i.get(cell_.H), i.get(cell_.origin), i.get(cell_.velocityGradient), i.get(images_), i.get(modulus_);
        i.get(pskin), i.get(prebuilds), i.get(s0), i.get(H0), i.get(ppairs);
        if (!(pskin > 0 && std::isfinite(pskin))) corrupt("periodic broad phase");
        pbroad_ = PeriodicBroadPhase(pskin);
        pbroad_.restore(std::move(s0), H0, std::move(ppairs), prebuilds);
    }
    i.get(magic);
    if (magic != kMagic) throw Error("simulation state: truncated or corrupt (no end mark)");
    started_ = started, forcesValid_ = valid;
    checkLoadedState();
}

void Simulation::checkLoadedState() const
{
    // What step() relies on and a saved run always satisfies (fuzz_checkpoint found these).
    const int nb = int(bodies_.size()), nw = int(walls_.size());
    if (periodic_) {
        try {
            cell_.validate();
        } catch (const Error&) {
            corrupt("periodic cell");
        }
        if (nw > 0 || images_.size() != bodies_.size() || !pbroad_.buildCell().allFinite() || !(pbroad_.buildCell().determinant() > 0))
            corrupt("periodic cell");
        if (!finiteVector(modulus_) || modulus_.minCoeff() < 0) corrupt("the cell's modulus");
        for (const auto& k : images_)
            if (k.cwiseAbs().maxCoeff() > (1 << 20)) corrupt("a body's image count");
        for (const auto& s : pbroad_.buildFractions())
            if (!finiteVector(s)) corrupt("periodic broad phase");
        for (const PeriodicPair& p : pbroad_.pairs())
            if (p.i < 0 || p.i >= p.j || p.j >= nb) corrupt("periodic broad-phase pair list");
    }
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
        if (r.a < 0 || r.a >= nb || r.b >= nb || wallOfSide(r.b) >= nw || !finiteVector(r.shift)) corrupt("contact records");
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
        const Contact& c = contacts_[k];
        const Contact& p = k > 0 ? contacts_[k - 1] : c;
        if (k > 0 && !(PeriodicPair{p.a, p.b, p.n} < PeriodicPair{c.a, c.b, c.n})) corrupt("contact order");
        if (!periodic_ && !c.n.isZero()) corrupt("a contact's image");
        const std::size_t nodesA = shape(bodies_[std::size_t(c.a)].shape).nodes().size(),
                          nodesB = !isWallSide(c.b) ? shape(bodies_[std::size_t(c.b)].shape).nodes().size() : 0;
        for (const NearNode& m : c.nearA)
            if (m.index >= nodesA) corrupt("a contact's node list");
        for (const NearNode& m : c.nearB)
            if (m.index >= nodesB) corrupt("a contact's node list");
        if ((c.nearValid && (!finiteVector(c.xa0) || !finiteVector(c.xb0) || !unit(c.qa0) || (!isWallSide(c.b) && !unit(c.qb0)))) ||
            !finiteVector(c.history.shear))
            corrupt("a contact's history");
    }
}

}  // namespace lsgrain
