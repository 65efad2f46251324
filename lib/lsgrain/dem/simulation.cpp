#include "lsgrain/dem/simulation.h"
#include "lsgrain/dem/cell_servo.h"
#include "lsgrain/dem/contact_side.h"

#include "lsgrain/error.h"

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <cmath>
#include <tbb/parallel_for.h>

namespace lsgrain {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string bodyName(int b) { return isWallSide(b) ? "wall " + std::to_string(wallOfSide(b)) : "body " + std::to_string(b); }

}  // namespace

double Simulation::omega2(const Shape& s, double k)
{
    const double r = s.boundingRadius();
    return k * (1 / s.mass() + r * r / s.principalInertia().minCoeff());
}

Simulation::Simulation(std::vector<std::shared_ptr<const Shape>> shapes, std::shared_ptr<const ContactLaw> law,
                       const SimulationOptions& o)
    : shapes_(std::move(shapes)), law_(std::move(law)), o_(o), dt_(o.dt)
{
    if (shapes_.empty()) throw Error("simulation: no shapes");
    for (const auto& s : shapes_)
        if (!s) throw Error("simulation: a null shape");
    if (!law_) throw Error("simulation: no contact law");
    if (!(o.dt >= 0 && std::isfinite(o.dt))) throw Error("simulation: dt must be >= 0 s (0 = automatic)");
    if (!(o.timeStepFactor > 0 && o.timeStepFactor < 2)) throw Error("simulation: time-step factor must lie in (0, 2)");
    if (!o.gravity.allFinite()) throw Error("simulation: gravity must be finite (m/s^2)");
    if (!(o.friction >= 0 && std::isfinite(o.friction))) throw Error("simulation: friction must be >= 0");
    if (!(o.localDamping >= 0 && o.localDamping < 1)) throw Error("simulation: local damping must lie in [0, 1)");
    if (!(o.globalDamping >= 0 && std::isfinite(o.globalDamping))) throw Error("simulation: global damping must be >= 0 (1/s)");
    if (!(o.skin >= 0 && o.nodeMargin >= 0 && std::isfinite(o.skin) && std::isfinite(o.nodeMargin)))
        throw Error("simulation: skin and node margin must be >= 0 (m)");
    if (!(o.initialOverlap >= 0 && o.maxOverlap > 0 && o.maxOverlap < 1))
        throw Error("simulation: overlap limits must lie in [0, 1) of the bounding radius");
}

int Simulation::addBody(const Body& b)
{
    if (b.shape < 0 || b.shape >= int(shapes_.size())) throw Error("simulation: body shape index " + std::to_string(b.shape) + " out of range");
    if (!finite(b.x) || !finite(b.v) || !finite(b.w) || !b.q.coeffs().allFinite() || std::abs(b.q.norm() - 1) > 1e-6)
        throw Error("simulation: body " + std::to_string(bodies_.size()) + " has a non-finite state or a non-unit quaternion");
    bodies_.push_back(b);
    images_.push_back(Eigen::Vector3i::Zero());
    if (periodic_) cell_.wrap(cell_.H.inverse(), bodies_.back().x, images_.back());
    forcesValid_ = false;
    return int(bodies_.size()) - 1;
}

int Simulation::addWall(const Wall& w)
{
    if (!finite(w.point) || !finite(w.velocity) || !finite(w.normal) || std::abs(w.normal.norm() - 1) > 1e-9)
        throw Error("simulation: wall " + std::to_string(walls_.size()) + " needs a finite point, velocity and unit normal");
    if (!(w.friction >= 0 && std::isfinite(w.friction))) throw Error("simulation: wall friction must be >= 0");
    if (periodic_) throw Error("simulation: a periodic cell has no walls");
    walls_.push_back(w);
    forcesValid_ = false;
    return int(walls_.size()) - 1;
}

void Simulation::setPeriodicCell(const PeriodicCell& cell)
{
    if (started_) throw Error("simulation: the periodic cell must be set before the first step");
    if (!walls_.empty()) throw Error("simulation: a periodic cell has no walls (" + std::to_string(walls_.size()) + " added)");
    cell.validate();
    cell_ = cell, periodic_ = true;
    const Eigen::Matrix3d Hinv = cell_.H.inverse();
    images_.assign(bodies_.size(), Eigen::Vector3i::Zero());
    for (std::size_t i = 0; i < bodies_.size(); ++i) cell_.wrap(Hinv, bodies_[i].x, images_[i]);
    forcesValid_ = false;
}

void Simulation::setVelocityGradient(const Eigen::Matrix3d& L)
{
    if (!periodic_) throw Error("simulation: a velocity gradient needs a periodic cell");
    if (!L.allFinite()) throw Error("simulation: the velocity gradient must be finite (1/s)");
    cell_.velocityGradient = L;
}

void Simulation::deformCell()
{
    const CellStep step(cell_, dt_);
    for (std::size_t i = 0; i < bodies_.size(); ++i) step.move(bodies_[i].x, images_[i]);
}

void Simulation::validateStart()
{
    if (bodies_.empty()) throw Error("simulation: no bodies");
    double mMin = 1e300, rMin = 1e300, aMin = 1e300, dxMin = 1e300, wMax = 0;
    for (const Body& b : bodies_) {
        const Shape& s = shape(b.shape);
        mMin = std::min(mMin, s.mass());
        rMin = std::min(rMin, s.boundingRadius());
        dxMin = std::min(dxMin, s.voxelSize());
        for (const auto& n : s.nodes()) aMin = std::min(aMin, n.area);
    }
    const double k = law_->minimumStiffness(aMin);
    for (const Body& b : bodies_) {  // one contact of stiffness k at the bounding radius: translation and rotation
        const Shape& s = shape(b.shape);
        wMax = std::max(wMax, std::sqrt(omega2(s, k)));
    }
    const double limit = 2 / wMax;
    if (dt_ == 0) dt_ = o_.timeStepFactor * std::sqrt(mMin / k);
    if (dt_ > limit)
        throw Error("simulation: time step " + num(dt_) + " s is above the stability limit " + num(limit) +
                    " s of one contact (2/omega, omega^2 = k (1/m + r^2/I_min))");
    broad_ = BroadPhase(o_.skin > 0 ? o_.skin : 0.1 * rMin);
    margin_ = o_.nodeMargin > 0 ? o_.nodeMargin : dxMin;
    if (periodic_) {
        pbroad_ = PeriodicBroadPhase(broad_.skin());
        double rMax = 0;
        for (const Body& b : bodies_) rMax = std::max(rMax, shape(b.shape).boundingRadius());
        checkMinimumImage(cell_, rMax, broad_.skin());
    }
    started_ = true;
}

void Simulation::updateContactList()
{
    const double skin = broad_.skin();
    std::vector<Eigen::Vector3d>& x = centres_;  // kept between steps: no allocation per step
    std::vector<double>& r = radii_;
    x.resize(bodies_.size()), r.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) x[i] = bodies_[i].x, r[i] = shape(bodies_[i].shape).boundingRadius();
    bool wallsMoved = wallPoint0_.size() != walls_.size();
    for (std::size_t w = 0; w < walls_.size() && !wallsMoved; ++w)
        wallsMoved = std::abs(walls_[w].normal.dot(walls_[w].point - wallPoint0_[w])) > 0.5 * skin || walls_[w].normal != wallNormal0_[w];
    std::vector<PeriodicPair> keys;
    if (periodic_) {
        if (!pbroad_.update(x, images_, r, cell_, contacts_.empty())) return;
        keys = pbroad_.pairs();
    } else {
        if (!broad_.update(x, r, wallsMoved || contacts_.empty())) return;
        wallPoint0_.clear(), wallNormal0_.clear();
        for (const Wall& w : walls_) wallPoint0_.push_back(w.point), wallNormal0_.push_back(w.normal);
        for (const auto& [i, j] : broad_.pairs()) keys.push_back({i, j, Eigen::Vector3i::Zero()});
        for (int i = 0; i < int(bodies_.size()); ++i)
            for (int w = 0; w < int(walls_.size()); ++w)
                if (walls_[std::size_t(w)].normal.dot(x[std::size_t(i)] - walls_[std::size_t(w)].point) < r[std::size_t(i)] + skin)
                    keys.push_back({i, wallSide(w), Eigen::Vector3i::Zero()});
        std::sort(keys.begin(), keys.end());
    }
    std::vector<Contact> next(keys.size());
    std::size_t old = 0;
    auto keyOf = [](const Contact& c) { return PeriodicPair{c.a, c.b, c.n}; };
    for (std::size_t k = 0; k < keys.size(); ++k) {  // both lists sorted: carry histories and node lists over
        while (old < contacts_.size() && keyOf(contacts_[old]) < keys[k]) ++old;
        if (old < contacts_.size() && keyOf(contacts_[old]) == keys[k])
            next[k] = std::move(contacts_[old]);
        else
            next[k].a = keys[k].i, next[k].b = keys[k].j, next[k].n = keys[k].n;
    }
    contacts_ = std::move(next);
}

void Simulation::evaluate(Contact& c, double dt) const
{
    const Body& A = bodies_[std::size_t(c.a)];
    if (periodic_) {  // b's image that a meets, both with their total velocity (fluctuation + mean flow)
        const std::size_t ia = std::size_t(c.a), ib = std::size_t(c.b);
        Body a = A, b = bodies_[ib];
        c.shift = cell_.H * (c.n - images_[ia] + images_[ib]).cast<double>();
        b.x += c.shift;
        a.v += cell_.flow(a.x), b.v += cell_.flow(b.x);
        Pose pb = poses_[ib];
        pb.x = b.x;
        c.eval = evaluateBodyPair(shape(a.shape), a, poses_[ia], shape(b.shape), b, pb, *law_, PairContactOptions{margin_, o_.bothDirections, o_.friction},
                                  dt, c, c.history);
        return;
    }
    if (!isWallSide(c.b)) {
        const Body& B = bodies_[std::size_t(c.b)];
        c.eval = evaluateBodyPair(shape(A.shape), A, poses_[std::size_t(c.a)], shape(B.shape), B, poses_[std::size_t(c.b)], *law_,
                                  PairContactOptions{margin_, o_.bothDirections, o_.friction}, dt, c, c.history);
    } else {
        c.eval = evaluateBodyWall(shape(A.shape), A, poses_[std::size_t(c.a)], walls_[std::size_t(wallOfSide(c.b))], *law_, margin_, dt, c,
                                  c.history);
    }
}

void Simulation::computeForces()
{
    if (!started_) validateStart();
    forces(0);
}

void Simulation::forces(double dt)
{
    for (const Body& b : bodies_)
        if (!finite(b.x) || !finite(b.v) || !finite(b.w))
            throw Error("simulation: blow-up at step " + std::to_string(steps_) + ": non-finite state of body " +
                        std::to_string(&b - bodies_.data()));
    poses_.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) poses_[i] = Pose{bodies_[i].q.toRotationMatrix(), bodies_[i].x};
    updateContactList();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, contacts_.size(), 8), [&](const auto& r) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) evaluate(contacts_[k], dt);
    });
    // Serial sums in the list's fixed order: the same bits for any thread count.
    F_.assign(bodies_.size(), Eigen::Vector3d::Zero());
    T_.assign(bodies_.size(), Eigen::Vector3d::Zero());
    stiffness_.assign(bodies_.size(), 0.0);
    for (Wall& w : walls_) w.force.setZero(), w.contacts = 0, w.stiffness = 0;
    records_.clear();
    elastic_ = 0;
    samples_ = 0;
    nodeListBuilds_ = 0;
    pairs_ = long(contacts_.size());
    modulus_.setZero();
    for (const Contact& c : contacts_) {
        samples_ += c.eval.samples;
        nodeListBuilds_ += c.eval.rebuilds;
        const ContactGeometry& g = c.eval.geometry;
        if (!g.touching()) continue;
        const Shape& sa = shape(bodies_[std::size_t(c.a)].shape);
        const double rMin = !isWallSide(c.b) ? std::min(sa.boundingRadius(), shape(bodies_[std::size_t(c.b)].shape).boundingRadius())
                                     : sa.boundingRadius();
        const double limit = (started_ && steps_ == 0 && dt == 0 ? o_.initialOverlap : o_.maxOverlap) * rMin;
        if (g.deep || g.depth > limit)
            throw Error(std::string(steps_ == 0 && dt == 0 ? "simulation: initial overlap" : "simulation: blow-up") + " between body " +
                        std::to_string(c.a) + " and " + bodyName(c.b) + ": " + (g.deep ? "a node lies deep inside" : num(g.depth) + " m deep") +
                        " (limit " + num(limit) + " m)");
        const ContactForce& f = c.eval.force;
        const bool wall = isWallSide(c.b);
        const Eigen::Vector3d& x0b = bodies_[std::size_t(wall ? c.a : c.b)].x;
        const Eigen::Vector3d xb = periodic_ ? Eigen::Vector3d(x0b + c.shift) : x0b;  // b's image in a periodic cell
        const ContactLoads l = contactLoads(c.eval, bodies_[std::size_t(c.a)].x, xb);
        F_[std::size_t(c.a)] += l.force;
        T_[std::size_t(c.a)] += l.torqueA;
        stiffness_[std::size_t(c.a)] += f.stiffness;
        if (!wall) {
            F_[std::size_t(c.b)] -= l.force;
            T_[std::size_t(c.b)] -= l.torqueB;
            stiffness_[std::size_t(c.b)] += f.stiffness;
        } else {
            Wall& w = walls_[std::size_t(wallOfSide(c.b))];
            w.force -= l.force;
            ++w.contacts;
            w.stiffness += f.stiffness;
        }
        elastic_ += f.energy;
        records_.push_back(contactRecord(c.a, c.b, c.eval, c.history.sliding));
        records_.back().shift = c.shift;
        if (periodic_) {
            modulus_ += affineModulusTerm(f.stiffness, records_.back().normal, bodies_[std::size_t(c.a)].x - xb);
        }
    }
    if (periodic_) modulus_ /= cell_.volume();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {  // a contact too stiff for dt would blow up
        const double w2 = bodyOmega2(i);
        if (dt_ * dt_ * w2 > 4)
            throw Error("simulation: blow-up at step " + std::to_string(steps_) + ": contacts on body " + std::to_string(i) +
                        " (stiffness " + num(stiffness_[i]) + " N/m) need dt < " + num(2 / std::sqrt(w2)) + " s, dt is " + num(dt_) + " s");
    }
    forcesValid_ = true;
}

void Simulation::step()
{
    if (!started_) validateStart();
    if (!forcesValid_) forces(0);
    const double h = 0.5 * dt_;
    const Damping damping{o_.localDamping, o_.globalDamping};
    auto kickAll = [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bodies_.size(), 64), [&](const auto& r) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) {
                Body& b = bodies_[i];
                const Shape& s = shape(b.shape);
                dampedKick(b, s.mass(), s.principalInertia(), F_[i] + s.mass() * o_.gravity, T_[i], damping, h);
            }
        });
    };
    kickAll();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bodies_.size(), 64), [&](const auto& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) drift(bodies_[i], shape(bodies_[i].shape).principalInertia(), dt_);
    });
    for (Wall& w : walls_) w.point += w.velocity * dt_;
    if (periodic_) deformCell();
    time_ += dt_;
    ++steps_;
    forces(dt_);
    kickAll();
}

void Simulation::run(long n)
{
    for (long k = 0; k < n; ++k) step();
}

void Simulation::adoptState(const std::vector<Body>& bodies, const std::vector<Wall>& walls, std::vector<ContactRecord> contacts, long steps,
                            double time, double elasticEnergy)
{
    if (bodies.size() != bodies_.size() || walls.size() != walls_.size())
        throw Error("simulation: adopted state has " + std::to_string(bodies.size()) + " bodies and " + std::to_string(walls.size()) +
                    " walls, this simulation " + std::to_string(bodies_.size()) + " and " + std::to_string(walls_.size()));
    for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].shape != bodies_[i].shape) throw Error("simulation: adopted body " + std::to_string(i) + " has another shape");
    bodies_ = bodies, walls_ = walls, records_ = std::move(contacts);
    steps_ = steps, time_ = time, elastic_ = elasticEnergy;
    contacts_.clear();
    F_.assign(bodies_.size(), Eigen::Vector3d::Zero());
    T_.assign(bodies_.size(), Eigen::Vector3d::Zero());
    for (const ContactRecord& r : records_) {
        const Eigen::Vector3d f = r.fn + r.ft;
        F_[std::size_t(r.a)] += f;
        if (!r.withWall()) F_[std::size_t(r.b)] -= f;
    }
    forcesValid_ = false;
}

void Simulation::adoptCell(const PeriodicCell& cell, const std::vector<Eigen::Vector3i>& images, const Eigen::Vector3d& modulus)
{
    if (!periodic_) throw Error("simulation: an adopted cell needs a periodic simulation");
    if (images.size() != bodies_.size())
        throw Error("simulation: adopted image counts for " + std::to_string(images.size()) + " bodies, this simulation has " + std::to_string(bodies_.size()));
    cell.validate();
    cell_ = cell, images_ = images, modulus_ = modulus;
    pbroad_.restore({}, cell_.H, {}, pbroad_.rebuilds());  // no pairs of its own: a checkpoint names the cell it was built in
}

double Simulation::kineticEnergy() const
{
    double e = 0;
    for (const Body& b : bodies_) e += lsgrain::kineticEnergy(b, shape(b.shape).mass(), shape(b.shape).principalInertia());
    return e;
}

double Simulation::potentialEnergy() const
{
    double e = 0;
    for (const Body& b : bodies_) e -= shape(b.shape).mass() * o_.gravity.dot(b.x);
    return e;
}

double Simulation::bodyOmega2(std::size_t i) const
{
    return omega2(shape(bodies_[i].shape), stiffness_[i]);
}

double Simulation::stableTimeStep() const
{
    double w2 = 0;
    for (std::size_t i = 0; i < stiffness_.size(); ++i) w2 = std::max(w2, bodyOmega2(i));
    return w2 > 0 ? 2 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
}

std::size_t Simulation::memoryBytes() const
{
    std::size_t n = bodies_.capacity() * sizeof(Body) + (F_.capacity() + T_.capacity()) * sizeof(Eigen::Vector3d) +
                    poses_.capacity() * sizeof(Pose) + stiffness_.capacity() * sizeof(double) +
                    records_.capacity() * sizeof(ContactRecord) + contacts_.capacity() * sizeof(Contact);
    for (const Contact& c : contacts_) n += (c.nearA.capacity() + c.nearB.capacity()) * sizeof(NearNode);
    return n;
}

}  // namespace lsgrain
