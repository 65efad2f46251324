// FixLsgrainWalls: rigid planes against level-set bodies inside LIGGGHTS, by
// dem/pair_contact.h's evaluateBodyWall (our engine's code) with pair lsgrain's law and margin.
// Each plane moves at its velocity (m/s) or under a servo (dem/servo_wall.h: sigma on AREA); every
// rank gets every wall contact (MPI_Allgatherv) and sums the wall forces, contact counts and
// stiffnesses in tag order, so every rank sees the same wall, bit for bit, and moves it the same way.
//   fix ID group lsgrain/walls plane PX PY PZ NX NY NZ [velocity VX VY VZ] [friction MU]
//                              [servo SIGMA_PA AREA_M2 ALPHA MAX_SPEED] [plane ...]
// The normal points to the bodies' side. Kept per atom and wall: the tangential spring and the
// sliding flag (4 doubles; they migrate with the atom and go into restart files); the wall's
// point and velocity go into the restart file. Output (f_ID[k], 5 per wall w, k = 5 w + 1..5):
// force on the wall x y z (N), contacts, the point's position along the normal (m).
#pragma once
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/contact_record.h"
#include "lsgrain/dem/pair_contact.h"
#include "lsgrain/dem/servo_wall.h"
#include "lsgrain/dem/wall.h"

#include "fix.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace lsgrain {

class PairLsgrain;

class FixLsgrainWalls : public LAMMPS_NS::Fix {
public:
    FixLsgrainWalls(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixLsgrainWalls() override;
    int setmask() override;
    void init() override;
    void setup_pre_force(int vflag) override;
    void pre_force(int) override {}
    void initial_integrate(int vflag) override;
    void post_force(int vflag) override;
    double compute_vector(int n) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int nlocal) override;
    int maxsize_restart() override;
    double memory_usage() override;

    const std::vector<Wall>& walls() const { return walls_; }
    /// Control from C++ (the same call on every rank): wall w on the servo (its area from the box
    /// when boxAreas is on) or at a constant velocity; the friction against bodies.
    void setServo(int w, const ServoWall& servo);
    void setVelocity(int w, const Eigen::Vector3d& velocity);
    void setFriction(int w, double mu) { walls_[std::size_t(w)].friction = mu; }
    /// Six walls in dem/contact_side.h's order (-x, +x, -y, +y, -z, +z): each face's area is the
    /// box's from their positions, as TriaxialRun sets it after every step.
    void setBoxAreas(bool on) { boxAreas_ = on; }
    /// A run's setup computes nothing: the walls keep the last step's forces (restart files keep them too).
    bool skipSetup = false;
    /// The last step's touching contacts of local atoms (b = wallSide(w), body k = tag k + 1) and their elastic energy (J).
    std::vector<ContactRecord> records;
    double elasticEnergy = 0;

protected:
    struct Control {
        bool servo = false;
        ServoWall law;
    };
    std::vector<Wall> walls_;
    std::vector<Control> control_;

private:
    void contacts(bool setup);
    PairLsgrain* pair_ = nullptr;
    double** history_ = nullptr;  // per atom: 4 doubles per wall
    int width_ = 0;
    std::unordered_map<std::uint64_t, NodeCache> cache_;
    long pass_ = 0;
    bool boxAreas_ = false;
};

}  // namespace lsgrain
