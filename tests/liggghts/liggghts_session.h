// LiggghtsSession: one in-process LIGGGHTS instance with lsgrain's styles, for the tests that
// compare it with our engine. Bodies are placed by tag (body k = tag k + 1) with their
// exact state written into the atom arrays; state() gathers every body's state on every rank.
#pragma once
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/shape.h"

#include <mpi.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lsgrain::test {

struct BodyState {
    Body body;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
};

class LiggghtsSession {
public:
    /// halfBox: the box is [-halfBox, halfBox]^3 (m), fixed boundaries; `types` atom types;
    /// LIGGGHTS's log (its errors too) goes to `log`.
    LiggghtsSession(double halfBox, int types, const std::string& log, const std::string& processors = "* * *");
    ~LiggghtsSession();
    void command(const std::string& line);
    /// Creates the bodies (radius = the shape's bounding radius, mass = the shape's).
    void addBodies(const std::vector<Body>& bodies, const std::vector<std::shared_ptr<const Shape>>& shapes);
    /// Every body's state, forces and torques, by tag, on every rank.
    std::vector<BodyState> state() const;
    LAMMPS_NS::LAMMPS* lammps() const { return lmp_; }

private:
    LAMMPS_NS::LAMMPS* lmp_ = nullptr;
};

}  // namespace lsgrain::test
