#include "lsgrain/liggghts/fix_lsgrain_walls.h"
#include "lsgrain/dem/box_walls.h"
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "lsgrain/error.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace lsgrain {
namespace {

constexpr int kWallHistory = 4;  // shear x y z (N, on the body), sliding
constexpr std::size_t kEntry = 6;  // a wall contact for the sums: tag, wall, force x y z, stiffness

double number(LAMMPS_NS::Error* error, const char* s, const char* what)
{
    char* end = nullptr;
    const double x = std::strtod(s, &end);
    if (!*s || *end || !std::isfinite(x)) error->all(FLERR, (std::string("fix lsgrain/walls: ") + what + " must be a number, not '" + s + "'").c_str());
    return x;
}

}  // namespace

FixLsgrainWalls::FixLsgrainWalls(LAMMPS* l, int narg, char** arg) : Fix(l, narg, arg)
{
    auto need = [&](int k, int n, const char* key) {
        if (k + n >= narg) error->all(FLERR, (std::string("fix lsgrain/walls: '") + key + "' needs " + std::to_string(n) + " values").c_str());
    };
    for (int k = 3; k < narg;) {
        const std::string key = arg[k];
        if (key == "plane") {
            need(k, 6, "plane");
            Wall w;
            for (int d = 0; d < 3; ++d) w.point[d] = number(error, arg[k + 1 + d], "plane point"), w.normal[d] = number(error, arg[k + 4 + d], "plane normal");
            if (!(w.normal.norm() > 0)) error->all(FLERR, "fix lsgrain/walls: a plane normal must not be zero");
            w.normal.normalize();
            walls_.push_back(w), control_.emplace_back();
            k += 7;
        } else if (walls_.empty()) {
            error->all(FLERR, ("fix lsgrain/walls: expected 'plane', not '" + key + "'").c_str());
        } else if (key == "velocity") {
            need(k, 3, "velocity");
            for (int d = 0; d < 3; ++d) walls_.back().velocity[d] = number(error, arg[k + 1 + d], "velocity");
            k += 4;
        } else if (key == "friction") {
            need(k, 1, "friction");
            walls_.back().friction = number(error, arg[k + 1], "friction");
            if (walls_.back().friction < 0) error->all(FLERR, "fix lsgrain/walls: friction must be >= 0");
            k += 2;
        } else if (key == "servo") {
            need(k, 4, "servo");
            Control& c = control_.back();
            c.servo = true;
            c.law.target = number(error, arg[k + 1], "servo stress");
            walls_.back().area = number(error, arg[k + 2], "servo area");
            c.law.alpha = number(error, arg[k + 3], "servo alpha");
            c.law.maxSpeed = number(error, arg[k + 4], "servo max speed");
            try {
                c.law.validate();
            } catch (const lsgrain::Error& e) {
                error->all(FLERR, (std::string("fix lsgrain/walls: ") + e.what()).c_str());
            }
            if (!(walls_.back().area > 0)) error->all(FLERR, "fix lsgrain/walls: servo area must be > 0 (m^2)");
            k += 5;
        } else {
            error->all(FLERR, ("fix lsgrain/walls: unknown keyword '" + key + "'").c_str());
        }
    }
    if (walls_.empty()) error->all(FLERR, "fix lsgrain/walls: no 'plane'");
    width_ = kWallHistory * int(walls_.size());
    vector_flag = 1, size_vector = 5 * int(walls_.size()), global_freq = 1, extvector = 0;
    restart_global = 1, restart_peratom = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    atom->add_callback(1);
    for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixLsgrainWalls::~FixLsgrainWalls()
{
    atom->delete_callback(id, 0);
    atom->delete_callback(id, 1);
    memory->destroy(history_);
}

int FixLsgrainWalls::setmask()
{
    return INITIAL_INTEGRATE | PRE_FORCE | POST_FORCE;
}

void FixLsgrainWalls::init()
{
    pair_ = dynamic_cast<PairLsgrain*>(force->pair);
    if (!pair_) error->all(FLERR, "fix lsgrain/walls needs pair_style lsgrain (its law and shapes)");
}

void FixLsgrainWalls::setup_pre_force(int)
{
    // Before the pair's setup forces, not after: fix lsgrain/nve's setup adds every queued load.
    if (!skipSetup) contacts(true);
}

void FixLsgrainWalls::initial_integrate(int)
{
    // Simulation::step and TriaxialRun: the servo sets the velocity from the last step's forces,
    // then the wall moves by velocity x dt.
    const double dt = update->dt;
    if (boxAreas_ && walls_.size() == 6) {
        const Eigen::Vector3d L = boxSize(walls_);
        for (int k = 0; k < kBoxWalls; ++k) walls_[std::size_t(k)].area = boxFaceArea(L, k);
    }
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        if (control_[w].servo) control_[w].law.control(walls_[w], dt);
        walls_[w].point += walls_[w].velocity * dt;
    }
}

void FixLsgrainWalls::post_force(int)
{
    contacts(false);
}

void FixLsgrainWalls::contacts(bool setup)
{
    const double dt = setup ? 0.0 : update->dt;
    const int nw = int(walls_.size());
    std::vector<double> local;  // per wall contact: tag, wall, force on the body x y z, stiffness
    ++pass_;
    records.clear();
    elasticEnergy = 0;
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(atom->mask[i] & groupbit)) continue;
        const Body A = pair_->body(i);
        const Shape& s = pair_->shapeOfType(atom->type[i]);
        const Pose pa{A.q.toRotationMatrix(), A.x};
        for (int w = 0; w < nw; ++w) {
            const Wall& wall = walls_[std::size_t(w)];
            double* h = &history_[i][kWallHistory * w];
            const std::uint64_t key = (std::uint64_t(std::uint32_t(atom->tag[i])) << 8) | std::uint64_t(w);
            if (wall.normal.dot(A.x - wall.point) >= s.boundingRadius()) {  // no node can reach the plane
                for (int k = 0; k < kWallHistory; ++k) h[k] = 0;
                cache_.erase(key);
                continue;
            }
            ContactHistory ch;
            ch.shear = Eigen::Vector3d(h[0], h[1], h[2]), ch.sliding = h[3] != 0;
            const ContactEvaluation e = evaluateBodyWall(s, A, pa, wall, pair_->law(), pair_->margin(), dt, cache_[key], ch);
            if (!setup) h[0] = ch.shear[0], h[1] = ch.shear[1], h[2] = ch.shear[2], h[3] = ch.sliding ? 1.0 : 0.0;
            const ContactGeometry& g = e.geometry;
            if (!g.touching()) continue;
            if (g.deep || g.depth > 0.25 * s.boundingRadius()) {
                const std::string m = "fix lsgrain/walls: blow-up at step " + std::to_string(update->ntimestep) + ": atom " +
                                      std::to_string(atom->tag[i]) + " is " + num(g.depth) + " m into wall " + std::to_string(w);
                error->one(FLERR, m.c_str());
            }
            const ContactLoads l = contactLoads(e, A.x, A.x);
            if (pair_->deferSums) pair_->addLoad(i, PairLsgrain::wallKey(atom->tag[i], w), l.force, l.torqueA);
            else
                for (int k = 0; k < 3; ++k) atom->f[i][k] += l.force[k], atom->torque[i][k] += l.torqueA[k];
            local.insert(local.end(), {double(atom->tag[i]), double(w), l.force[0], l.force[1], l.force[2], e.force.stiffness});
            records.push_back(contactRecord(atom->tag[i] - 1, wallSide(w), e, ch.sliding));
            elasticEnergy += e.force.energy;
        }
    }
    // Every rank gets every wall contact and sums them in tag order, as Simulation::forces does in
    // its sorted contact list: the same wall forces, bit for bit, whatever the ranks.
    std::vector<double> all = allGather(world, local);
    const std::size_t count = all.size() / kEntry;
    std::vector<std::size_t> order(count);
    for (std::size_t k = 0; k < count; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return all[kEntry * x] < all[kEntry * y]; });
    for (Wall& w : walls_) w.force.setZero(), w.contacts = 0, w.stiffness = 0;
    for (std::size_t k : order) {
        const double* e = &all[kEntry * k];
        Wall& w = walls_[std::size_t(e[1])];
        w.force -= Eigen::Vector3d(e[2], e[3], e[4]);
        ++w.contacts;
        w.stiffness += e[5];
    }
}

void FixLsgrainWalls::setServo(int w, const ServoWall& servo)
{
    control_[std::size_t(w)].servo = true;
    control_[std::size_t(w)].law = servo;
}

void FixLsgrainWalls::setVelocity(int w, const Eigen::Vector3d& v)
{
    control_[std::size_t(w)].servo = false;
    walls_[std::size_t(w)].velocity = v;
}

double FixLsgrainWalls::compute_vector(int n)
{
    const Wall& w = walls_[std::size_t(n / 5)];
    switch (n % 5) {
    case 3: return w.contacts;
    case 4: return w.normal.dot(w.point);
    default: return w.force[n % 5];
    }
}

void FixLsgrainWalls::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    std::vector<double> d;
    for (const Wall& w : walls_)
        for (int k = 0; k < 3; ++k) d.push_back(w.point[k]);
    for (const Wall& w : walls_)
        for (int k = 0; k < 3; ++k) d.push_back(w.velocity[k]);
    for (const Wall& w : walls_) d.insert(d.end(), {w.force[0], w.force[1], w.force[2], double(w.contacts), w.stiffness});
    const int size = int(d.size() * sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(d.data(), sizeof(double), d.size(), fp);
}

void FixLsgrainWalls::restart(char* buf)
{
    const auto* d = reinterpret_cast<const double*>(buf);
    const std::size_t n = walls_.size();
    for (std::size_t w = 0; w < n; ++w)
        for (int k = 0; k < 3; ++k) walls_[w].point[k] = d[3 * w + std::size_t(k)], walls_[w].velocity[k] = d[3 * (n + w) + std::size_t(k)];
    for (std::size_t w = 0; w < n; ++w) {
        const double* f = d + 6 * n + 5 * w;
        walls_[w].force = Eigen::Vector3d(f[0], f[1], f[2]), walls_[w].contacts = int(f[3]), walls_[w].stiffness = f[4];
    }
}

void FixLsgrainWalls::grow_arrays(int nmax)
{
    memory->grow(history_, nmax, width_, "lsgrain/walls:history");
}

void FixLsgrainWalls::copy_arrays(int i, int j, int)
{
    std::memcpy(history_[j], history_[i], sizeof(double) * std::size_t(width_));
}

void FixLsgrainWalls::set_arrays(int i)
{
    std::memset(history_[i], 0, sizeof(double) * std::size_t(width_));
}

int FixLsgrainWalls::pack_exchange(int i, double* buf)
{
    std::memcpy(buf, history_[i], sizeof(double) * std::size_t(width_));
    return width_;
}

int FixLsgrainWalls::unpack_exchange(int nlocal, double* buf)
{
    std::memcpy(history_[nlocal], buf, sizeof(double) * std::size_t(width_));
    return width_;
}

int FixLsgrainWalls::pack_restart(int i, double* buf)
{
    buf[0] = width_ + 1;
    std::memcpy(buf + 1, history_[i], sizeof(double) * std::size_t(width_));
    return width_ + 1;
}

void FixLsgrainWalls::unpack_restart(int nlocal, int nth)
{
    double** extra = atom->extra;
    int m = 0;
    for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
    std::memcpy(history_[nlocal], &extra[nlocal][m + 1], sizeof(double) * std::size_t(width_));
}

int FixLsgrainWalls::size_restart(int)
{
    return width_ + 1;
}

int FixLsgrainWalls::maxsize_restart()
{
    return width_ + 1;
}

double FixLsgrainWalls::memory_usage()
{
    return double(atom->nmax) * width_ * sizeof(double) + double(cache_.size()) * sizeof(NodeCache);
}

}  // namespace lsgrain
