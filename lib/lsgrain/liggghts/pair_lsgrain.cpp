#include "lsgrain/liggghts/pair_lsgrain.h"
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/fix_lsgrain_cell.h"

#include "lsgrain/dem/shape_library.h"
#include "lsgrain/error.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_set>

using namespace LAMMPS_NS;

namespace lsgrain {
namespace {

constexpr int kPairHistory = 4;       // shear x y z (N, on the lower tag), sliding (0 | 1)
constexpr double kMaxOverlap = 0.25;  // blow-up: overlap / smaller bounding radius (SimulationOptions)

// Loaded once per rank: pair_style re-definitions and read_restart reuse them.
std::map<std::string, std::vector<std::shared_ptr<const Shape>>>& loadedLibraries()
{
    static std::map<std::string, std::vector<std::shared_ptr<const Shape>>> m;
    return m;
}

}  // namespace

PairLsgrain::PairLsgrain(LAMMPS* l) : Pair(l)
{
    single_enable = 0;
    restartinfo = 1;
    one_coeff = 1;
    no_virial_fdotr_compute = 1;
}

PairLsgrain::~PairLsgrain()
{
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
}

void PairLsgrain::allocate()
{
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= n; j++) setflag[i][j] = 0;
}

void PairLsgrain::apply(const std::vector<std::string>& args)
{
    // Every rank parses and loads; a failure anywhere is one ERROR line from rank 0 (error->all).
    LiggghtsPairSettings s;
    std::shared_ptr<const ContactLaw> law;
    std::vector<std::shared_ptr<const Shape>> shapes;
    const std::string failure = firstFailure(world, [&] {
        s = parsePairSettings(args);
        law = std::make_shared<LinearContactLaw>(s.law);
        const std::vector<std::string> files = readShapeLibraryFile(s.library);
        std::string key = s.grid + "|" + num(s.density) + "|" + std::to_string(s.nodes) + "|" + num(s.scale);
        for (const auto& f : files) key += "|" + f;
        auto& lib = loadedLibraries()[key];
        if (lib.empty()) {
            ShapeLibraryOptions o;
            o.grid = s.grid, o.density = s.density, o.nodes = s.nodes, o.scale = s.scale;
            lib = loadShapeLibrary(files, o);
        }
        shapes = lib;
    });
    if (!failure.empty()) error->all(FLERR, failure.c_str());
    if (shapes != shapes_) cache_.clear();
    s_ = s, args_ = args, shapes_ = shapes, law_ = law;
    double dx = 1e300;
    maxRadius_ = 0;
    for (const auto& sh : shapes_) dx = std::min(dx, sh->voxelSize()), maxRadius_ = std::max(maxRadius_, sh->boundingRadius());
    margin_ = s_.margin > 0 ? s_.margin : dx;  // Simulation's default: one voxel of the finest shape
}

void PairLsgrain::settings(int narg, char** arg)
{
    apply(std::vector<std::string>(arg, arg + narg));
}

void PairLsgrain::coeff(int narg, char** arg)
{
    if (narg != 2 || std::strcmp(arg[0], "*") != 0 || std::strcmp(arg[1], "*") != 0)
        error->all(FLERR, "pair_coeff for lsgrain: use 'pair_coeff * *' (the atom type is the shape index)");
    if (!allocated) allocate();
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
}

Body PairLsgrain::body(int i) const
{
    if (!ellipsoids_) ellipsoids_ = static_cast<const AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    const double* q = ellipsoids_->bonus[atom->ellipsoid[i]].quat;
    Body b;
    b.shape = atom->type[i] - 1;
    b.x = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
    b.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    b.v = Eigen::Vector3d(atom->v[i][0], atom->v[i][1], atom->v[i][2]);
    b.w = Eigen::Vector3d(atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]);
    return b;
}

void PairLsgrain::checkAtoms()
{
    // Collective: every rank checks its atoms, rank 0 reports the first problem.
    const std::string failure = firstFailure(world, [&] {
        if (atom->ntypes > int(shapes_.size()))
            throw Error("pair lsgrain: " + std::to_string(atom->ntypes) + " atom types but the library " + s_.library + " has " +
                        std::to_string(shapes_.size()) + " shapes (type t is shape t)");
        for (int i = 0; i < atom->nlocal; i++) {
            const std::string who = "pair lsgrain: atom " + std::to_string(atom->tag[i]);
            if (atom->ellipsoid[i] < 0) throw Error(who + " has no orientation (set its ellipsoid shape)");
            const Shape& sh = shapeOfType(atom->type[i]);
            if (s_.setAtoms) atom->radius[i] = sh.boundingRadius(), atom->rmass[i] = sh.mass();
            if (atom->radius[i] < sh.boundingRadius() * (1 - 1e-12))
                throw Error(who + ": radius " + num(atom->radius[i]) + " m is below its shape's bounding radius " + num(sh.boundingRadius()) + " m");
        }
    });
    if (!failure.empty()) error->all(FLERR, failure.c_str());
}

void PairLsgrain::init_style()
{
    if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->style_match("ellipsoid"))
        error->all(FLERR, "pair lsgrain needs 'atom_style hybrid granular ellipsoid'");
    if (force->newton_pair) error->all(FLERR, "pair lsgrain needs 'newton off' (contact history)");
    if (comm->ghost_velocity == 0) error->all(FLERR, "pair lsgrain needs 'communicate single vel yes'");
    if (!atom->tag_enable) error->all(FLERR, "pair lsgrain needs atom IDs");
    ellipsoids_ = static_cast<const AtomVecEllipsoid*>(atom->style_match("ellipsoid"));
    checkAtoms();
    cell_ = nullptr;
    for (int k = 0; k < modify->nfix; ++k)
        if (auto* c = dynamic_cast<FixLsgrainCell*>(modify->fix[k])) cell_ = c;
    comm_forward = cell_ ? 3 : 0;
    if (modify->find_fix("contacthistory") < 0) {
        const char* a[] = {"contacthistory", "all", "contacthistory", "4", "shearx", "0", "sheary", "0", "shearz", "0", "sliding", "0"};
        modify->add_fix(12, const_cast<char**>(a));
    }
    int r = neighbor->request(this);
    neighbor->requests[r]->half = 0;
    neighbor->requests[r]->gran = 1;
    r = neighbor->request(this);
    neighbor->requests[r]->id = 1;
    neighbor->requests[r]->half = 0;
    neighbor->requests[r]->granhistory = 1;
    neighbor->requests[r]->dnum = kPairHistory;
}

void PairLsgrain::init_list(int id, NeighList* l)
{
    if (id == 0) list = l;
    else if (id == 1) listgranhistory = l;
}

double PairLsgrain::init_one(int i, int j)
{
    return shapeOfType(i).boundingRadius() + shapeOfType(j).boundingRadius();
}

void PairLsgrain::compute(int eflag, int vflag)
{
    if (eflag || vflag) ev_setup(eflag, vflag);
    else evflag = 0;
    computeflag = 1;
    const bool setup = update->setupflag;
    if (setup && skipSetup) return;
    ++pass_;
    const double dt = setup ? 0.0 : update->dt;  // Simulation::computeForces: dt = 0 before the first step
    const int nlocal = atom->nlocal;
    int* tag = atom->tag;
    double **f = atom->f, **tq = atom->torque;
    int** touch = list->listgranhistory->firstneigh;
    double** hist = list->listgranhistory->firstdouble;
    const PairContactOptions po{margin_, s_.bothDirections, s_.friction};
    contactsLast = samplesLast = rebuildsLast = 0;
    records.clear();
    cellTerms.clear();
    elasticEnergy = 0;
    std::unordered_set<std::uint64_t> touching;
    if (cell_) {  // every ghost learns its owner's own position (pack_comm)
        own_.resize(std::size_t(nlocal + atom->nghost));
        for (int i = 0; i < nlocal; i++) own_[std::size_t(i)] = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
        comm->forward_comm_pair(this);
    }
    for (int ii = 0; ii < list->inum; ii++) {
        const int i = list->ilist[ii];
        const int* jl = list->firstneigh[i];
        for (int jj = 0; jj < list->numneigh[i]; jj++) {
            const int j = jl[jj] & NEIGHMASK;
            // The lower tag is the first body: both ranks of a pair across a boundary do the same arithmetic.
            const int a = tag[i] < tag[j] ? i : j, b = a == i ? j : i;
            double* h = &hist[i][kPairHistory * jj];
            const Shape &sa = shapeOfType(atom->type[a]), &sb = shapeOfType(atom->type[b]);
            Body A = body(a), B = body(b);
            Eigen::Vector3d shift = Eigen::Vector3d::Zero();
            if (cell_) {  // Simulation::evaluate: a at its own position, b's image, total velocities
                const PeriodicCell& cell = cell_->cell();
                A.x = own_[std::size_t(a)], B.x = own_[std::size_t(b)];
                shift = cell.H * (imageOf(b) - imageOf(a)).cast<double>();
                B.x += shift;
                A.v += cell.flow(A.x), B.v += cell.flow(B.x);
            }
            if ((A.x - B.x).norm() >= sa.boundingRadius() + sb.boundingRadius()) {
                touch[i][jj] = 0;
                std::fill(h, h + kPairHistory, 0.0);
                continue;
            }
            const std::uint64_t key = (std::uint64_t(std::uint32_t(tag[a])) << 32) | std::uint32_t(tag[b]);
            CachedNodes& cached = cache_[key];
            cached.used = pass_;
            ContactHistory ch;
            ch.shear = Eigen::Vector3d(h[0], h[1], h[2]);
            ch.sliding = h[3] != 0;
            const Pose pa{A.q.toRotationMatrix(), A.x}, pb{B.q.toRotationMatrix(), B.x};
            const ContactEvaluation e = evaluateBodyPair(sa, A, pa, sb, B, pb, *law_, po, dt, cached.nodes, ch);
            samplesLast += e.samples, rebuildsLast += e.rebuilds;
            const ContactGeometry& g = e.geometry;
            if (!setup) {  // a run's setup recomputes forces: the kept spring is not advanced twice
                h[0] = ch.shear[0], h[1] = ch.shear[1], h[2] = ch.shear[2], h[3] = ch.sliding ? 1.0 : 0.0;
                touch[i][jj] = g.touching() ? 1 : 0;
            }
            if (!g.touching()) continue;
            ++contactsLast;
            const double limit = kMaxOverlap * std::min(sa.boundingRadius(), sb.boundingRadius());
            if (g.deep || g.depth > limit) {
                const std::string m = "pair lsgrain: blow-up at step " + std::to_string(update->ntimestep) + " between atoms " +
                                      std::to_string(tag[a]) + " and " + std::to_string(tag[b]) + ": " +
                                      (g.deep ? std::string("a node lies deep inside") : num(g.depth) + " m deep") + " (limit " + num(limit) + " m)";
                error->one(FLERR, m.c_str());
            }
            const ContactLoads l = contactLoads(e, A.x, B.x);
            if (deferSums) {
                if (a < nlocal) addLoad(a, loadKey(tag[a], tag[b]), l.force, l.torqueA);
                if (b < nlocal) addLoad(b, loadKey(tag[b], tag[a]), -l.force, -l.torqueB);
            } else {
                if (a < nlocal)
                    for (int k = 0; k < 3; k++) f[a][k] += l.force[k], tq[a][k] += l.torqueA[k];
                if (b < nlocal)
                    for (int k = 0; k < 3; k++) f[b][k] -= l.force[k], tq[b][k] -= l.torqueB[k];
            }
            if (eflag_global) eng_vdwl += (a < nlocal && b < nlocal ? 1.0 : 0.5) * e.force.energy;
            if (a < nlocal) {  // as Simulation::forces records it
                records.push_back(contactRecord(tag[a] - 1, tag[b] - 1, e, ch.sliding));
                elasticEnergy += e.force.energy;
                if (cell_) {
                    // Contact histories and node lists are kept per pair of tags: one touching image a pass.
                    if (!touching.insert(key).second)
                        error->one(FLERR, ("pair lsgrain: atoms " + std::to_string(tag[a]) + " and " + std::to_string(tag[b]) + " touch through two images at step " +
                                           std::to_string(update->ntimestep) + ": the periodic cell is too narrow for the LIGGGHTS route (more bodies, or lsgrain's own engine)").c_str());
                    records.back().shift = shift;
                    const Eigen::Vector3d& xb = own_[std::size_t(b)];
                    const Eigen::Vector3d m = affineModulusTerm(e.force.stiffness, records.back().normal, A.x - B.x);
                    cellTerms.push_back({{A.x[0], A.x[1], A.x[2]}, {xb[0], xb[1], xb[2]}, {m[0], m[1], m[2]}});
                }
            }
        }
    }
    if (pass_ % 100 == 0)  // forget node lists of pairs no longer in contact range (they are rebuilt on need)
        for (auto it = cache_.begin(); it != cache_.end();) it = it->second.used + 100 < pass_ ? cache_.erase(it) : std::next(it);
}

Eigen::Vector3i PairLsgrain::imageOf(int i) const
{
    if (i < atom->nlocal) return Eigen::Vector3i::Zero();
    const Eigen::Vector3d d = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]) - own_[std::size_t(i)];
    return Eigen::Vector3i(int(std::lround(d[0] / domain->prd[0])), int(std::lround(d[1] / domain->prd[1])), int(std::lround(d[2] / domain->prd[2])));
}

int PairLsgrain::pack_comm(int n, int* list, double* buf, int, int*)
{
    // The owner's position without the periodic shift that LIGGGHTS adds to the ghost's x. Returns
    // the numbers per atom (LIGGGHTS's Comm::forward_comm_pair multiplies by the atom count).
    for (int k = 0; k < n; ++k)
        for (int d = 0; d < 3; ++d) buf[3 * k + d] = own_[std::size_t(list[k])][d];
    return 3;
}

void PairLsgrain::unpack_comm(int n, int first, double* buf)
{
    for (int k = 0; k < n; ++k) own_[std::size_t(first + k)] = Eigen::Vector3d(buf[3 * k], buf[3 * k + 1], buf[3 * k + 2]);
}

void PairLsgrain::addLoad(int atom, long key, const Eigen::Vector3d& f, const Eigen::Vector3d& t)
{
    loads_.push_back({atom, key, {f[0], f[1], f[2]}, {t[0], t[1], t[2]}});
}

void PairLsgrain::sumLoads()
{
    std::sort(loads_.begin(), loads_.end(), [](const Load& x, const Load& y) { return x.atom != y.atom ? x.atom < y.atom : x.key < y.key; });
    for (std::size_t k = 0; k < loads_.size();) {
        const int i = loads_[k].atom;
        Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();  // Simulation::forces: from zero, then the rest
        for (; k < loads_.size() && loads_[k].atom == i; ++k)
            F += Eigen::Vector3d(loads_[k].f[0], loads_[k].f[1], loads_[k].f[2]), T += Eigen::Vector3d(loads_[k].t[0], loads_[k].t[1], loads_[k].t[2]);
        for (int d = 0; d < 3; ++d) atom->f[i][d] = F[d] + atom->f[i][d], atom->torque[i][d] = T[d] + atom->torque[i][d];
    }
    loads_.clear();
}

void PairLsgrain::setFriction(double mu)
{
    s_.friction = mu;
    const std::string b = exactNumber(mu);
    for (std::size_t k = 0; k + 1 < args_.size(); k += 2)
        if (args_[k] == "friction") {
            args_[k + 1] = b;
            return;
        }
    args_.push_back("friction"), args_.push_back(b);
}

void* PairLsgrain::extract(const char* name, int& dim)
{
    dim = 0;
    return std::strcmp(name, "computeflag") == 0 ? static_cast<void*>(&computeflag) : nullptr;
}

void PairLsgrain::write_restart(FILE* fp)
{
    // The pair_style arguments, so that read_restart rebuilds the same law and shapes.
    if (comm->me != 0) return;
    const int n = int(args_.size());
    std::fwrite(&n, sizeof n, 1, fp);
    for (const auto& s : args_) {
        const int len = int(s.size());
        std::fwrite(&len, sizeof len, 1, fp);
        std::fwrite(s.data(), 1, s.size(), fp);
    }
}

void PairLsgrain::read_restart(FILE* fp, const int, const int)
{
    std::vector<std::string> args;
    int n = 0, ok = 1;
    if (comm->me == 0) {
        ok = std::fread(&n, sizeof n, 1, fp) == 1 && n >= 0 && n < 1000;
        for (int k = 0; ok && k < n; ++k) {
            int len = 0;
            ok = std::fread(&len, sizeof len, 1, fp) == 1 && len >= 0 && len < 100000;
            std::string s(std::size_t(ok ? len : 0), '\0');
            ok = ok && std::fread(&s[0], 1, s.size(), fp) == s.size();
            args.push_back(s);
        }
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, world);
    if (!ok) error->all(FLERR, "pair lsgrain: the restart file's pair settings are truncated");
    broadcastStrings(world, args);
    apply(args);
    allocate();
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
}

}  // namespace lsgrain
