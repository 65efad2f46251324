// Probe: a custom pair style, a contact-history fix subclass and a servo plane-wall fix,
// registered at runtime into Debian's libliggghts (3.8.0) from the driver.
#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include "lammps.h"
#include "pair.h"
#include "fix.h"
#include "fix_contact_history.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "update.h"
#include "atom_vec_ellipsoid.h"
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

// ---- access to the PRIVATE Modify::fix_map (standard-conforming: access checks are waived in
// explicit instantiations, [temp.spec]/6 C++17 17.7.2/12) -------------------------------------
typedef std::map<std::string, Fix *(*)(LAMMPS *, int, char **)> FixMap;
struct ModifyFixMapTag { typedef FixMap *Modify::*type; friend type fixMapMember(ModifyFixMapTag); };
template <typename Tag, typename Tag::type M> struct Rob { friend typename Tag::type fixMapMember(Tag) { return M; } };
template struct Rob<ModifyFixMapTag, &Modify::fix_map>;

// ---------------------------------------------------------------------------------------------
class PairLsgrainProbe : public Pair {
public:
  int computeflag = 0;           // read by the history fix (like PairGran's "computeflag")
  long calls = 0;
  PairLsgrainProbe(LAMMPS *l) : Pair(l) { single_enable = 0; no_virial_fdotr_compute = 1; }
  ~PairLsgrainProbe() {
    if (allocated) { memory->destroy(setflag); memory->destroy(cutsq); }
    if (atom->ellipsoid_flag) {
      long l[2] = {ghostChecked, ghostMismatch}, g[2];
      MPI_Allreduce(l, g, 2, MPI_LONG, MPI_SUM, world);
      if (comm->me == 0) fprintf(stdout, "[lsgrain/probe] ghost quat+angmom checks: %ld, bitwise mismatches vs owner: %ld\n", g[0], g[1]);
    }
  }
  void allocate() {
    allocated = 1; int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 0; i <= n; i++) for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  }
  void settings(int narg, char **arg) {
    if (narg != 3) error->all(FLERR, "pair_style lsgrain/probe: expected kn kt mu");
    kn = atof(arg[0]); kt = atof(arg[1]); mu = atof(arg[2]);
  }
  void coeff(int, char **) {
    if (!allocated) allocate();
    for (int i = 1; i <= atom->ntypes; i++) for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
  }
  void init_style() {
    if (!atom->radius_flag || !atom->omega_flag) error->all(FLERR, "lsgrain/probe needs radius and omega");
    if (comm->ghost_velocity == 0) error->all(FLERR, "lsgrain/probe needs 'communicate single vel yes'");
    if (force->newton_pair) error->all(FLERR, "lsgrain/probe with history needs newton pair off");
    // history fix: 3 doubles per contact (shear displacement, canonical: on the lower-tag atom)
    if (modify->find_fix("contacthistory") < 0) {
      const char *a[] = {"contacthistory", "all", "contacthistory", "3", "sx", "0", "sy", "0", "sz", "0"};
      modify->add_fix(10, (char **) a);
    }
    int r = neighbor->request(this); neighbor->requests[r]->half = 0; neighbor->requests[r]->gran = 1;
    r = neighbor->request(this); neighbor->requests[r]->id = 1; neighbor->requests[r]->half = 0;
    neighbor->requests[r]->granhistory = 1; neighbor->requests[r]->dnum = 3;
    double rmax = 0, g;
    for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, atom->radius[i]);
    MPI_Allreduce(&rmax, &g, 1, MPI_DOUBLE, MPI_MAX, world); maxrad = g;
    if (comm->me == 0) fprintf(screen, "[lsgrain/probe] init_style: kn=%g kt=%g mu=%g maxrad=%g\n", kn, kt, mu, maxrad);
  }
  void init_list(int id, NeighList *p) { if (id == 0) list = p; else if (id == 1) listgranhistory = p; }
  double init_one(int, int) { return 2 * maxrad; }
  void compute(int eflag, int vflag) {
    if (eflag || vflag) ev_setup(eflag, vflag); else evflag = 0;
    ++calls;
    computeflag = 1;
    if (atom->ellipsoid_flag) checkGhostOrientation();
    const bool shearupdate = !update->setupflag;
    double **x = atom->x, **v = atom->v, **f = atom->f, **om = atom->omega, **tq = atom->torque;
    double *rad = atom->radius; int *tag = atom->tag; const int nlocal = atom->nlocal;
    const double dt = update->dt;
    int **touch = list->listgranhistory->firstneigh; double **hist = list->listgranhistory->firstdouble;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii]; int *jl = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jl[jj] & NEIGHMASK;
        // canonical order: a = lower tag, so both ranks holding a cross-boundary pair do the same arithmetic
        const int a = tag[i] < tag[j] ? i : j, b = a == i ? j : i;
        double d[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
        const double rsq = d[0]*d[0] + d[1]*d[1] + d[2]*d[2], rs = rad[a] + rad[b];
        double *s = &hist[i][3 * jj];
        if (dropHistory && neighbor->ago == 0) { s[0] = s[1] = s[2] = 0; }   // control: forget history at each rebuild
        if (rsq >= rs * rs) { touch[i][jj] = 0; s[0] = s[1] = s[2] = 0; continue; }
        touch[i][jj] = 1;
        const double r = std::sqrt(rsq), n[3] = {d[0]/r, d[1]/r, d[2]/r}, ov = rs - r;
        // relative velocity of a w.r.t. b at the contact point
        double ca[3], cb[3]; for (int k = 0; k < 3; k++) { ca[k] = -(rad[a] - 0.5*ov)*n[k]; cb[k] = (rad[b] - 0.5*ov)*n[k]; }
        double vr[3];
        for (int k = 0; k < 3; k++) { int k1 = (k+1)%3, k2 = (k+2)%3;
          vr[k] = v[a][k] + (om[a][k1]*ca[k2] - om[a][k2]*ca[k1]) - v[b][k] - (om[b][k1]*cb[k2] - om[b][k2]*cb[k1]); }
        const double vn = vr[0]*n[0] + vr[1]*n[1] + vr[2]*n[2];
        if (shearupdate) for (int k = 0; k < 3; k++) s[k] += (vr[k] - vn*n[k]) * dt;
        const double sn = s[0]*n[0] + s[1]*n[1] + s[2]*n[2];
        for (int k = 0; k < 3; k++) s[k] -= sn * n[k];                  // keep in tangent plane
        const double fn = kn * ov; double ft[3], ftm = 0;
        for (int k = 0; k < 3; k++) { ft[k] = -kt * s[k]; ftm += ft[k]*ft[k]; }
        ftm = std::sqrt(ftm);
        if (ftm > mu * fn && ftm > 0) { const double sc = mu*fn/ftm; for (int k = 0; k < 3; k++) { ft[k] *= sc; s[k] = -ft[k]/kt; } }
        double F[3]; for (int k = 0; k < 3; k++) F[k] = fn*n[k] + ft[k];   // on a
        double Ta[3], Tb[3];
        for (int k = 0; k < 3; k++) { int k1 = (k+1)%3, k2 = (k+2)%3; Ta[k] = ca[k1]*ft[k2] - ca[k2]*ft[k1]; Tb[k] = -(cb[k1]*ft[k2] - cb[k2]*ft[k1]); }
        // newton off: update local atoms only (the other rank does its own copy of a ghost pair)
        if (a < nlocal) for (int k = 0; k < 3; k++) { f[a][k] += F[k]; tq[a][k] += Ta[k]; }
        if (b < nlocal) for (int k = 0; k < 3; k++) { f[b][k] -= F[k]; tq[b][k] += Tb[k]; }
      }
    }
  }
  void *extract(const char *str, int &dim) { dim = 0; return strcmp(str, "computeflag") == 0 ? (void *) &computeflag : NULL; }
  void write_restart(FILE *fp) { double p[3] = {kn, kt, mu}; fwrite(p, sizeof(double), 3, fp); }
  void read_restart(FILE *fp, const int, const int) {
    allocate(); double p[3] = {0, 0, 0};
    if (comm->me == 0 && fread(p, sizeof(double), 3, fp) != 3) error->one(FLERR, "lsgrain/probe: short restart");
    MPI_Bcast(p, 3, MPI_DOUBLE, 0, world); kn = p[0]; kt = p[1]; mu = p[2];
    for (int i = 1; i <= atom->ntypes; i++) for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
  }
  // Every ghost's quaternion and angular momentum must equal its owner's (forward comm each step).
  long ghostChecked = 0, ghostMismatch = 0;
  void checkGhostOrientation() {
    AtomVecEllipsoid *av = (AtomVecEllipsoid *) atom->style_match("ellipsoid");
    if (!av) error->all(FLERR, "probe: no ellipsoid sub-style");
    const int n = atom->natoms, nl = atom->nlocal, nall = nl + atom->nghost;
    std::vector<double> mine(8 * (n + 1), 0.0), all(8 * (n + 1), 0.0);
    for (int i = 0; i < nl; i++) {
      const double *q = av->bonus[atom->ellipsoid[i]].quat; double *d = &mine[8 * atom->tag[i]];
      for (int k = 0; k < 4; k++) d[k] = q[k];
      for (int k = 0; k < 3; k++) d[4 + k] = atom->angmom[i][k];
      d[7] = 1;
    }
    MPI_Allreduce(mine.data(), all.data(), 8 * (n + 1), MPI_DOUBLE, MPI_SUM, world);
    long c = 0, bad = 0;
    for (int j = nl; j < nall; j++) {
      const double *q = av->bonus[atom->ellipsoid[j]].quat, *d = &all[8 * atom->tag[j]]; ++c;
      bool ok = d[7] == 1;
      for (int k = 0; k < 4; k++) ok = ok && q[k] == d[k];
      for (int k = 0; k < 3; k++) ok = ok && atom->angmom[j][k] == d[4 + k];
      if (!ok) ++bad;
    }
    ghostChecked += c; ghostMismatch += bad;
  }
private:
  double kn = 0, kt = 0, mu = 0, maxrad = 0;
  bool dropHistory = getenv("LSGRAIN_PROBE_DROP_HISTORY") != NULL;
};

// The stock FixContactHistory::init() binds to force->pair_match("gran",1) and dereferences it
// (NULL for any other pair style).  Subclass: same storage/migration/restart, our own init().
class FixLsgrainHistory : public FixContactHistory {
public:
  FixLsgrainHistory(LAMMPS *l, int n, char **a) : FixContactHistory(l, n, a) {}
  void init() {
    PairLsgrainProbe *p = dynamic_cast<PairLsgrainProbe *>(force->pair);
    if (!p) { FixContactHistory::init(); return; }       // stock pair gran: unchanged behaviour
    if (atom->tag_enable == 0) error->all(FLERR, "Contact history requires atoms have IDs");
    pair_gran_ = p; computeflag_ = &p->computeflag; allocate_pages();
  }
  long arrived = 0, arrivedWithHistory = 0;
  int unpack_exchange(int nlocal, double *buf) {
    int m = FixContactHistory::unpack_exchange(nlocal, buf);
    ++arrived; if (npartner_[nlocal] > 0) ++arrivedWithHistory;
    return m;
  }
  ~FixLsgrainHistory() {
    long l[2] = {arrived, arrivedWithHistory}, g[2];
    MPI_Allreduce(l, g, 2, MPI_LONG, MPI_SUM, world);
    if (comm->me == 0) fprintf(stdout, "[history] atoms migrated in: %ld, of them carrying contact history: %ld\n", g[0], g[1]);
  }
};

// Servo-controlled plane wall z = zw (normal +z) pushing atoms up; wall force reduced over ranks.
class FixLsgrainServoWall : public Fix {
public:
  FixLsgrainServoWall(LAMMPS *l, int narg, char **arg) : Fix(l, narg, arg) {
    if (narg != 8) error->all(FLERR, "fix lsgrain/servowall: expected z0 dir(+1|-1) kn Ftarget gain");
    zw = atof(arg[3]); dir = atof(arg[4]); kn = atof(arg[5]); ftarget = atof(arg[6]); gain = atof(arg[7]);
    scalar_flag = 1; vector_flag = 1; size_vector = 2; global_freq = 1; extscalar = 0; extvector = 0;
    restart_global = 1;
  }
  int setmask() { return POST_FORCE; }
  void setup(int vflag) { post_force(vflag); }
  void post_force(int) {
    double **x = atom->x, **f = atom->f, *rad = atom->radius; int *mask = atom->mask;
    double local[2] = {0, 0}, global[2];
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double ov = rad[i] - dir * (x[i][2] - zw);
      if (ov > 0) { f[i][2] += dir * kn * ov; local[0] += kn * ov; local[1] += 1; }
    }
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);   // same wall force on every rank
    fwall = global[0]; ncontact = global[1];
    if (!update->setupflag) zw -= dir * gain * (fwall - ftarget) * update->dt;   // servo: retreat if pushed too hard
  }
  double compute_scalar() { return zw; }
  double compute_vector(int n) { return n == 0 ? fwall : ncontact; }
  void write_restart(FILE *fp) { if (comm->me == 0) { int n = sizeof(double); double z = zw; fwrite(&n, sizeof(int), 1, fp); fwrite(&z, sizeof(double), 1, fp); } }
  void restart(char *buf) { zw = *(double *) buf; }
private:
  double zw, dir, kn, ftarget, gain, fwall = 0, ncontact = 0;
};

static Pair *createPairProbe(LAMMPS *l) { return new PairLsgrainProbe(l); }
static Fix *createHistory(LAMMPS *l, int n, char **a) { return new FixLsgrainHistory(l, n, a); }
static Fix *createServoWall(LAMMPS *l, int n, char **a) { return new FixLsgrainServoWall(l, n, a); }

void lsgrain_register_styles(LAMMPS *lmp) {
  (*lmp->force->pair_map)["lsgrain/probe"] = &createPairProbe;
  FixMap *fm = lmp->modify->*fixMapMember(ModifyFixMapTag());
  (*fm)["contacthistory"] = &createHistory;       // replaces the stock creator; falls back to stock init()
  (*fm)["lsgrain/servowall"] = &createServoWall;
  int me; MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) printf("[driver] registered pair lsgrain/probe, fix lsgrain/servowall, contacthistory override; fix_map size %zu\n", fm->size());
}
