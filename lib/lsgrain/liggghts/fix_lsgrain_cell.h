// FixLsgrainCell: our engine's periodic cell (dem/periodic_cell.h) inside LIGGGHTS, for `boundary
// p p p` boxes: after the drift it deforms the cell by its velocity gradient and maps and wraps
// the atoms with dem/periodic_cell.h's CellStep (Simulation::step's arithmetic), keeps each atom's
// image flags and sets LIGGGHTS's box to the cell. Pair lsgrain reads the cell from it: contacts
// with images, branch vectors across the faces, velocities as fluctuations about the mean flow
// v = L (x - centre) (what atom->v holds). Optionally the triaxial cell servo
// (dem/cell_servo.h: triaxialCellGradient) sets L before each step from the cell's Love-Weber
// stress and affine modulus of the last force pass, which every rank sums from every contact in
// the order of our engine's contact list (MPI_Allgatherv), so every rank moves the cell the same
// way, bit for bit, and as Simulation does.
//   fix ID all lsgrain/cell      (the cell and the control are set from C++: setCell, setControl)
// Orthorhombic cells only (LIGGGHTS's box is the cell). The cell, its velocity gradient, stress
// and modulus go into restart files. Units: SI.
#pragma once
#include "lsgrain/dem/cell_servo.h"
#include "lsgrain/dem/contact_record.h"
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/periodic_cell.h"

#include "fix.h"

#include <Eigen/Core>
#include <vector>

namespace lsgrain {

class PairLsgrain;

class FixLsgrainCell : public LAMMPS_NS::Fix {
public:
    FixLsgrainCell(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    int setmask() override;
    void init() override;
    void setup(int vflag) override;
    void post_integrate() override;
    void post_force(int vflag) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;

    const PeriodicCell& cell() const { return cell_; }
    /// The cell (orthorhombic, its velocity gradient diagonal); sets LIGGGHTS's box to it. The same call on every rank.
    void setCell(const PeriodicCell& cell);
    /// From the next step on the velocity gradient follows the triaxial servo: shear false, every
    /// axis on `servo`; shear true, x and y on it and z at axialSpeed (m/s). The same call on every rank.
    void setControl(const CellServo& servo, bool shear, double axialSpeed);
    /// The last force pass's Love-Weber stress of the body contacts over the cell (Pa) and affine modulus (Pa).
    const Eigen::Matrix3d& stress() const { return stress_; }
    const Eigen::Vector3d& modulus() const { return modulus_; }
    /// A run's setup computes nothing (the last step's stress and modulus stay).
    bool skipSetup = false;
    /// LIGGGHTS's image flags (atom->image) as whole cells crossed, and back.
    static Eigen::Vector3i imageOf(int image);
    static int packImage(const Eigen::Vector3i& k);

private:
    void setBox();
    void sums();
    PeriodicCell cell_;
    Eigen::Matrix3d stress_ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d modulus_ = Eigen::Vector3d::Zero();
    CellServo servo_;
    bool controlled_ = false, shear_ = false;
    double axialSpeed_ = 0;
    PairLsgrain* pair_ = nullptr;
    std::vector<double> local_;          // sums(): this rank's contacts (reused each step)
    std::vector<ContactRecord> records_;
    std::vector<Body> bodies_;
};

}  // namespace lsgrain
