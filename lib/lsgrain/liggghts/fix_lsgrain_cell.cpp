#include "lsgrain/liggghts/fix_lsgrain_cell.h"
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/pair_lsgrain.h"

#include "lsgrain/dem/love_weber.h"
#include "lsgrain/error.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace lsgrain {
namespace {

constexpr int kRestart = 9 + 3 + 9 + 9 + 3;  // H, origin, L, stress, modulus

}  // namespace

Eigen::Vector3i FixLsgrainCell::imageOf(int image)
{
    return {int(image & IMGMASK) - IMGMAX, int((image >> IMGBITS) & IMGMASK) - IMGMAX, int(image >> IMG2BITS) - IMGMAX};
}

int FixLsgrainCell::packImage(const Eigen::Vector3i& k)
{
    return (tagint(k.z() + IMGMAX) & IMGMASK) << IMG2BITS | (tagint(k.y() + IMGMAX) & IMGMASK) << IMGBITS | (tagint(k.x() + IMGMAX) & IMGMASK);
}

FixLsgrainCell::FixLsgrainCell(LAMMPS* l, int narg, char** arg) : Fix(l, narg, arg)
{
    if (narg != 3) error->all(FLERR, "fix lsgrain/cell takes no arguments (the cell is set by its host: liggghts/liggghts_engine.h)");
    box_change_size = 1;
    restart_global = 1;
}

int FixLsgrainCell::setmask()
{
    return POST_INTEGRATE | POST_FORCE;
}

void FixLsgrainCell::init()
{
    pair_ = dynamic_cast<PairLsgrain*>(force->pair);
    if (!pair_) error->all(FLERR, "fix lsgrain/cell needs pair_style lsgrain");
    if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic || domain->triclinic)
        error->all(FLERR, "fix lsgrain/cell needs an orthogonal box periodic in x, y and z (boundary p p p)");
}

void FixLsgrainCell::setCell(const PeriodicCell& cell)
{
    const Eigen::Matrix3d off = cell.H - Eigen::Matrix3d(cell.H.diagonal().asDiagonal());
    const Eigen::Matrix3d offL = cell.velocityGradient - Eigen::Matrix3d(cell.velocityGradient.diagonal().asDiagonal());
    if (!off.isZero(0) || !offL.isZero(0)) error->all(FLERR, "fix lsgrain/cell: the LIGGGHTS route takes orthorhombic cells only (a diagonal H and velocity gradient)");
    cell_ = cell;
    setBox();
}

void FixLsgrainCell::setControl(const CellServo& servo, bool shear, double axialSpeed)
{
    servo_ = servo, shear_ = shear, axialSpeed_ = axialSpeed, controlled_ = true;
}

void FixLsgrainCell::setBox()
{
    // LIGGGHTS's box a hair wider than the cell: its pbc() never wraps an atom that CellStep has
    // just put inside (the wrap stays ours, bit for bit). Ghost positions use this box only to find
    // neighbours: pair lsgrain places images with the cell's own H (pair_lsgrain.h).
    const Eigen::Vector3d L = cell_.H.diagonal(), pad = 1e-9 * L;
    for (int k = 0; k < 3; ++k) domain->boxlo[k] = cell_.origin[k] - pad[k], domain->boxhi[k] = cell_.origin[k] + L[k] + pad[k];
    domain->set_global_box();
    domain->set_local_box();
}

void FixLsgrainCell::post_integrate()
{
    // Simulation::step: the servo's gradient from the last step's forces (TriaxialRun::controlBoundary),
    // then the cell's step after the drift.
    const double dt = update->dt;
    if (controlled_) cell_.velocityGradient = triaxialCellGradient(servo_, shear_, axialSpeed_, stress_, modulus_, cell_.H.diagonal(), dt);
    const CellStep step(cell_, dt);
    for (int i = 0; i < atom->nlocal; ++i) {
        Eigen::Vector3d x(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
        Eigen::Vector3i k = imageOf(atom->image[i]);
        step.move(x, k);
        if (k.cwiseAbs().maxCoeff() >= IMGMAX)
            error->one(FLERR, ("fix lsgrain/cell: atom " + std::to_string(atom->tag[i]) + " crossed the cell more than " + std::to_string(IMGMAX - 1) + " times").c_str());
        for (int d = 0; d < 3; ++d) atom->x[i][d] = x[d];
        atom->image[i] = packImage(k);
    }
    setBox();
}

void FixLsgrainCell::setup(int)
{
    if (!skipSetup) sums();
}

void FixLsgrainCell::post_force(int)
{
    sums();
}

void FixLsgrainCell::sums()
{
    // Every body contact of the pass on every rank, in our engine's list order (a, b), so that
    // loveWeberStress and the modulus sum the same numbers in the same order (Simulation::forces).
    constexpr std::size_t kEntry = 20;  // a, b, fn, ft, shift, x_a, x_b, modulus term
    std::vector<double>& local = local_;  // members: no allocation per step once grown
    local.clear();
    for (std::size_t k = 0; k < pair_->records.size(); ++k) {
        const ContactRecord& r = pair_->records[k];
        const PairLsgrain::CellTerm& t = pair_->cellTerms[k];
        local.insert(local.end(), {double(r.a), double(r.b), r.fn[0], r.fn[1], r.fn[2], r.ft[0], r.ft[1], r.ft[2], r.shift[0], r.shift[1], r.shift[2]});
        local.insert(local.end(), {t.xa[0], t.xa[1], t.xa[2], t.xb[0], t.xb[1], t.xb[2], t.modulus[0], t.modulus[1], t.modulus[2]});
    }
    const std::vector<double> all = allGather(world, local);
    const std::size_t n = all.size() / kEntry;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        const double *p = &all[kEntry * x], *q = &all[kEntry * y];
        return p[0] != q[0] ? p[0] < q[0] : p[1] < q[1];
    });
    std::vector<ContactRecord>& records = records_;
    std::vector<Body>& bodies = bodies_;
    records.assign(n, ContactRecord{});
    bodies.resize(std::size_t(atom->natoms));  // only the positions of bodies in contact are read
    modulus_.setZero();
    for (std::size_t k = 0; k < n; ++k) {
        const double* e = &all[kEntry * order[k]];
        ContactRecord& r = records[k];
        r.a = int(e[0]), r.b = int(e[1]);
        r.fn = Eigen::Vector3d(e[2], e[3], e[4]), r.ft = Eigen::Vector3d(e[5], e[6], e[7]), r.shift = Eigen::Vector3d(e[8], e[9], e[10]);
        bodies[std::size_t(r.a)].x = Eigen::Vector3d(e[11], e[12], e[13]);
        bodies[std::size_t(r.b)].x = Eigen::Vector3d(e[14], e[15], e[16]);
        modulus_ += Eigen::Vector3d(e[17], e[18], e[19]);
    }
    modulus_ /= cell_.volume();
    // TriaxialRun's loveWeber(false): the product of the cell's edge lengths as a Vector3d (Eigen's
    // product over a matrix's diagonal rounds in another order) as the volume.
    stress_ = loveWeberStress(records, bodies, Eigen::Vector3d(cell_.H.diagonal()).prod(), false);
}

void FixLsgrainCell::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    double d[kRestart];
    std::copy(cell_.H.data(), cell_.H.data() + 9, d);
    std::copy(cell_.origin.data(), cell_.origin.data() + 3, d + 9);
    std::copy(cell_.velocityGradient.data(), cell_.velocityGradient.data() + 9, d + 12);
    std::copy(stress_.data(), stress_.data() + 9, d + 21);
    std::copy(modulus_.data(), modulus_.data() + 3, d + 30);
    const int size = int(sizeof d);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(d, sizeof(double), kRestart, fp);
}

void FixLsgrainCell::restart(char* buf)
{
    const auto* d = reinterpret_cast<const double*>(buf);
    std::copy(d, d + 9, cell_.H.data());
    std::copy(d + 9, d + 12, cell_.origin.data());
    std::copy(d + 12, d + 21, cell_.velocityGradient.data());
    std::copy(d + 21, d + 30, stress_.data());
    std::copy(d + 30, d + 33, modulus_.data());
    setBox();
}

}  // namespace lsgrain
