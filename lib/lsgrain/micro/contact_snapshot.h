// ContactSnapshot: every contact of one LS-DEM state with what the micromechanical measures need
// (paper section 5): bodies, contact point, normal, normal and tangential force vectors, branch
// vector (centroid a -> centroid b) and both centroid-to-contact vectors, sliding flag; plus the
// box (V of Eq. 7) and the protocol state. Saved as a versioned binary file (exact doubles, read
// back by readContactSnapshot) and as CSV (for any other tool). Units: m, N, s.
#pragma once
#include "lsgrain/dem/contact_side.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lsgrain {

class Simulation;  // dem/simulation.h: only contactSnapshot() reads one

struct ContactSample {
    int a = 0, b = 0;           ///< bodies; b: a body or a wall side (dem/contact_side.h; then xb = point, branch = ra)
    bool sliding = false;
    bool withWall() const { return isWallSide(b); }
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< m
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, from b towards a
    Eigen::Vector3d fn = Eigen::Vector3d::Zero(), ft = Eigen::Vector3d::Zero();  ///< N, on a (b gets minus)
    Eigen::Vector3d branch = Eigen::Vector3d::Zero();  ///< m, centroid a -> centroid b
    Eigen::Vector3d ra = Eigen::Vector3d::Zero(), rb = Eigen::Vector3d::Zero();  ///< m, centroid -> contact point
};

struct ContactSnapshot {
    double time = 0;            ///< s
    long step = 0;
    int stage = 0;              ///< stageNumber of the triaxial stage (triaxial_stage.h); -1: none
    double eps1 = 0;            ///< axial strain
    Eigen::Vector3d box = Eigen::Vector3d::Zero();  ///< m, edge lengths (V = product)
    int bodies = 0;
    std::vector<ContactSample> contacts;
    double volume() const { return box.prod(); }
};

/// The contacts of the simulation's last force pass.
ContactSnapshot contactSnapshot(const Simulation& sim, const Eigen::Vector3d& box, int stage = -1, double eps1 = 0);

/// Binary format version written by writeContactSnapshot.
constexpr int kContactSnapshotVersion = 1;
/// Atomic writes; throw lsgrain::Error naming the file.
void writeContactSnapshot(const ContactSnapshot& s, const std::string& path);
void writeContactSnapshotCsv(const ContactSnapshot& s, const std::string& path);
/// Throws lsgrain::Error "FILE: problem" for a missing file, another format or version, or a
/// truncated or inconsistent file.
ContactSnapshot readContactSnapshot(const std::string& path);

}  // namespace lsgrain
