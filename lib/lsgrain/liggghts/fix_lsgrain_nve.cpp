#include "lsgrain/liggghts/fix_lsgrain_nve.h"
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/error.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace lsgrain {

FixLsgrainNve::FixLsgrainNve(LAMMPS* l, int narg, char** arg) : Fix(l, narg, arg)
{
    for (int k = 3; k < narg; k += 2) {
        const std::string key = arg[k];
        if (k + 1 >= narg) error->all(FLERR, ("fix lsgrain/nve: keyword '" + key + "' needs a value").c_str());
        char* end = nullptr;
        const double v = std::strtod(arg[k + 1], &end);
        const bool number = *arg[k + 1] && !*end && std::isfinite(v);
        if (key == "local_damping") {
            if (!number || !(v >= 0 && v < 1)) error->all(FLERR, "fix lsgrain/nve: local_damping must lie in [0, 1)");
            damping.local = v;
        } else if (key == "global_damping") {
            if (!number || !(v >= 0)) error->all(FLERR, "fix lsgrain/nve: global_damping must be >= 0 (1/s)");
            damping.global = v;
        } else {
            error->all(FLERR, ("fix lsgrain/nve: unknown keyword '" + key + "'").c_str());
        }
    }
    time_integrate = 1;
    restart_peratom = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    atom->add_callback(1);
    for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixLsgrainNve::~FixLsgrainNve()
{
    atom->delete_callback(id, 0);
    atom->delete_callback(id, 1);
    memory->destroy(last_);
}

void FixLsgrainNve::setup(int)
{
    pair_->sumLoads();
    if (!keepForces) return;
    for (int i = 0; i < atom->nlocal; ++i)
        for (int k = 0; k < 3; ++k) atom->f[i][k] = last_[i][k], atom->torque[i][k] = last_[i][3 + k];
}

void FixLsgrainNve::grow_arrays(int nmax)
{
    memory->grow(last_, nmax, 6, "lsgrain/nve:last");
}

void FixLsgrainNve::copy_arrays(int i, int j, int)
{
    std::memcpy(last_[j], last_[i], 6 * sizeof(double));
}

void FixLsgrainNve::set_arrays(int i)
{
    std::memset(last_[i], 0, 6 * sizeof(double));
}

int FixLsgrainNve::pack_exchange(int i, double* buf)
{
    std::memcpy(buf, last_[i], 6 * sizeof(double));
    return 6;
}

int FixLsgrainNve::unpack_exchange(int nlocal, double* buf)
{
    std::memcpy(last_[nlocal], buf, 6 * sizeof(double));
    return 6;
}

int FixLsgrainNve::pack_restart(int i, double* buf)
{
    buf[0] = 7;
    std::memcpy(buf + 1, last_[i], 6 * sizeof(double));
    return 7;
}

void FixLsgrainNve::unpack_restart(int nlocal, int nth)
{
    double** extra = atom->extra;
    int m = 0;
    for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
    std::memcpy(last_[nlocal], &extra[nlocal][m + 1], 6 * sizeof(double));
}

int FixLsgrainNve::setmask()
{
    return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixLsgrainNve::init()
{
    pair_ = dynamic_cast<PairLsgrain*>(force->pair);
    if (!pair_) error->all(FLERR, "fix lsgrain/nve needs pair_style lsgrain (it holds the shapes)");
    const std::string failure = firstFailure(world, [&] {
        for (int i = 0; i < atom->nlocal; i++) {
            if (!(atom->mask[i] & groupbit)) continue;
            const double m = pair_->shapeOfType(atom->type[i]).mass();
            if (!(std::abs(atom->rmass[i] - m) <= 1e-12 * m))
                throw Error("fix lsgrain/nve: atom " + std::to_string(atom->tag[i]) + " has mass " + num(atom->rmass[i]) +
                            " kg, its shape " + num(m) + " kg (set the mass to density x volume)");
        }
    });
    if (!failure.empty()) error->all(FLERR, failure.c_str());
    pair_->deferSums = true;  // the loads are added up here, in our engine's order (pair_lsgrain.h)
}

void FixLsgrainNve::integrate(bool first)
{
    auto* av = static_cast<AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    const double dt = update->dt, h = 0.5 * dt;
    for (int i = 0; i < atom->nlocal; i++) {
        if (!(atom->mask[i] & groupbit)) continue;
        if (!first)
            for (int k = 0; k < 3; ++k) last_[i][k] = atom->f[i][k], last_[i][3 + k] = atom->torque[i][k];
        Body b = pair_->body(i);
        const Shape& s = pair_->shapeOfType(atom->type[i]);
        const Eigen::Vector3d& I = s.principalInertia();
        // Simulation::step's kick, with F and T from every force fix (pair, walls, gravity)
        dampedKick(b, s.mass(), I, Eigen::Vector3d(atom->f[i][0], atom->f[i][1], atom->f[i][2]),
                   Eigen::Vector3d(atom->torque[i][0], atom->torque[i][1], atom->torque[i][2]), damping, h);
        if (first) drift(b, I, dt);
        double* q = av->bonus[atom->ellipsoid[i]].quat;
        q[0] = b.q.w(), q[1] = b.q.x(), q[2] = b.q.y(), q[3] = b.q.z();
        const Eigen::Vector3d L = angularMomentum(b, I);
        for (int k = 0; k < 3; ++k) {
            atom->x[i][k] = b.x[k];
            atom->v[i][k] = b.v[k];
            atom->omega[i][k] = b.w[k];
            atom->angmom[i][k] = L[k];
        }
    }
}

void FixLsgrainNve::initial_integrate(int)
{
    integrate(true);
}

void FixLsgrainNve::final_integrate()
{
    pair_->sumLoads();
    integrate(false);
}

}  // namespace lsgrain
