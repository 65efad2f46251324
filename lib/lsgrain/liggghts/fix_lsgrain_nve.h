// FixLsgrainNve: our engine's integrator inside LIGGGHTS (issue 16 item 2): velocity Verlet for
// translation and the symplectic splitting of dem/rigid_body.h for rotation, with the shape's
// mass and principal moments (pair lsgrain's library), Cundall's local damping and global
// damping as in Simulation::step. State: x, v, the ellipsoid bonus's quaternion and omega (world,
// rad/s); angmom is kept equal to the angular momentum for LIGGGHTS's own output.
//   fix ID group lsgrain/nve [local_damping ALPHA] [global_damping C]     (C in 1/s)
// The atoms' mass must equal their shape's (density x volume; checked in init, 1e-12 relative):
// fix gravity and thermo use it. Units: SI.
#pragma once
#include "fix.h"

namespace lsgrain {

class PairLsgrain;

class FixLsgrainNve : public LAMMPS_NS::Fix {
public:
    FixLsgrainNve(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    int setmask() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void final_integrate() override;
    void reset_dt() override {}

private:
    void integrate(bool first);
    PairLsgrain* pair_ = nullptr;
    double localDamping_ = 0, globalDamping_ = 0;
};

}  // namespace lsgrain
