// ContactRecord: one touching contact as the last force pass saw it, in the world frame, with the
// forces on body a. What Simulation::contacts() lists and what contact snapshots, stresses
// (dem/love_weber.h) and the micromechanics (micro/) read. Units: m, N.
#pragma once
#include "lsgrain/dem/contact_side.h"

#include <Eigen/Core>

namespace lsgrain {

struct ContactRecord {
    int a = 0, b = 0;              ///< bodies; b: a body, or a wall side (dem/contact_side.h)
    Eigen::Vector3d point, normal; ///< m; unit, from b towards a
    Eigen::Vector3d fn, ft;        ///< N, on a
    double overlap = 0;            ///< deepest node, m
    int nodes = 0;                 ///< penetrating nodes (both directions)
    int nodesA = 0;                ///< of them, a's nodes inside b
    bool sliding = false;
    /// m: where b's image lies from b in a periodic cell (dem/periodic_cell.h): a touches the
    /// body at bodies[b].x + shift; zero inside the cell and for walls.
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    bool withWall() const { return isWallSide(b); }
    int wall() const { return wallOfSide(b); }  ///< when withWall()
};

}  // namespace lsgrain
