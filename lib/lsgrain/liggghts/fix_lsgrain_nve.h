// FixLsgrainNve: our engine's integrator inside LIGGGHTS: velocity Verlet for
// translation and the symplectic splitting of dem/rigid_body.h for rotation, with the shape's
// mass and principal moments (pair lsgrain's library), Cundall's local damping and global
// damping: dem/rigid_body.h's dampedKick and drift, the calls of Simulation::step. State: x, v,
// the ellipsoid bonus's quaternion and omega (world, rad/s); angmom is kept equal to the angular
// momentum for LIGGGHTS's own output.
//   fix ID group lsgrain/nve [local_damping ALPHA] [global_damping C]     (C in 1/s)
// The atoms' mass must equal their shape's (density x volume; checked in init, 1e-12 relative):
// fix gravity and thermo use it. Each atom's last total force and torque are kept (they migrate
// and go into restart files): with keepForces, a run's setup puts them back instead of the
// setup's own (dt = 0) forces, so a run in chunks, a write_restart between them or a restart
// continues as one run would (liggghts/liggghts_engine.h). Units: SI.
#pragma once
#include "lsgrain/dem/rigid_body.h"

#include "fix.h"

namespace lsgrain {

class PairLsgrain;

class FixLsgrainNve : public LAMMPS_NS::Fix {
public:
    FixLsgrainNve(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixLsgrainNve() override;
    int setmask() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void final_integrate() override;
    void reset_dt() override {}
    void setup(int vflag) override;
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int) override { return 7; }
    int maxsize_restart() override { return 7; }

    bool keepForces = false;
    /// From the keywords; a host that builds the fix (liggghts/liggghts_engine.h) sets it as numbers.
    Damping damping;

private:
    void integrate(bool first);
    double** last_ = nullptr;  // per atom: force x y z, torque x y z of the last step
    PairLsgrain* pair_ = nullptr;
};

}  // namespace lsgrain
