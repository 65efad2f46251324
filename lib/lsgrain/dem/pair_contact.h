// One LS-DEM contact, evaluated for any host (paper section 4.1): our Simulation
// and the LIGGGHTS pair style (liggghts/pair_lsgrain.h) call these same functions, so the physics has one
// copy. Inputs: the two bodies' shapes, states and poses (or a body and a wall plane), the law,
// dt, and the contact's two pieces of kept state:
//  - ContactHistory (dem/contact_law.h): the tangential spring and the sliding flag, 4 numbers in
//    the first body's orientation; in LIGGGHTS it lives in the contact-history fix;
//  - NodeCache: the nodes that may touch, a conservative filter rebuilt when the relative motion
//    exceeds 0.9 x margin. Its size varies (0 to all nodes of both shapes), which a fixed-size
//    history slot cannot hold: Simulation keeps it in its contact list, LIGGGHTS in a rank-local
//    cache keyed by the two atom tags. A fresh or rebuilt cache gives the same penetrating nodes.
// Outputs: the geometry, the law's force on the first body, and the node samples made.
// Units: SI (m, s, kg, N).
#pragma once
#include "lsgrain/dem/contact_geometry.h"
#include "lsgrain/dem/contact_law.h"
#include "lsgrain/dem/contact_record.h"
#include "lsgrain/dem/rigid_body.h"
#include "lsgrain/dem/shape.h"
#include "lsgrain/dem/wall.h"

#include <Eigen/Geometry>

namespace lsgrain {

/// Nodes that may touch, and the poses they were listed at (world). For a wall, xb0 is the
/// wall's point then and qb0 is unused.
struct NodeCache {
    NodeList nearA, nearB;
    Eigen::Vector3d xa0 = Eigen::Vector3d::Zero(), xb0 = Eigen::Vector3d::Zero();
    Eigen::Quaterniond qa0 = Eigen::Quaterniond::Identity(), qb0 = Eigen::Quaterniond::Identity();
    bool nearValid = false;
    bool firstIsMaster = true;  ///< one-direction rule: whose nodes were listed
};

struct PairContactOptions {
    double margin = 0;           ///< node-list margin, m (> 0)
    bool bothDirections = true;  ///< dem/simulation.h SimulationOptions::bothDirections
    double friction = 0;         ///< Coulomb mu between the bodies
};

struct ContactEvaluation {
    ContactGeometry geometry;  ///< the push on the first body
    ContactForce force;        ///< the law's result (on the first body)
    long samples = 0;          ///< level-set and plane samples made
    int rebuilds = 0;          ///< node lists rebuilt (0 or 1)
};

/// Force, and torques about each body's centroid, of one evaluation (world; N, N m). For a wall
/// contact torqueB is zero and the wall takes -force.
struct ContactLoads {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torqueA = Eigen::Vector3d::Zero(), torqueB = Eigen::Vector3d::Zero();
};

/// Bound on how far any point of a body (bounding radius r) moved since pose (x0, q0): m.
double bodyMotion(const Body& b, double boundingRadius, const Eigen::Vector3d& x0, const Eigen::Quaterniond& q0);
/// Bound on how far any point of body a (bounding radius radiusA) moved in body b's frame since the
/// poses (xa0, qa0) and (xb0, qb0): the change of a's position in b's frame plus the change of the
/// relative rotation times radiusA. m. Unit quaternions.
double relativeMotion(const Body& a, double radiusA, const Eigen::Vector3d& xa0, const Eigen::Quaterniond& qa0, const Body& b,
                      const Eigen::Vector3d& xb0, const Eigen::Quaterniond& qb0);

/// Body a against body b. pa, pb: the bodies' poses (x, R of q).
ContactEvaluation evaluateBodyPair(const Shape& sa, const Body& A, const Pose& pa, const Shape& sb, const Body& B, const Pose& pb,
                                   const ContactLaw& law, const PairContactOptions& options, double dt, NodeCache& cache,
                                   ContactHistory& history);

/// Body a against a wall plane (its friction is the wall's).
ContactEvaluation evaluateBodyWall(const Shape& sa, const Body& A, const Pose& pa, const Wall& wall, const ContactLaw& law,
                                   double margin, double dt, NodeCache& cache, ContactHistory& history);

/// The loads of evaluation e on bodies at xa and xb (for a wall, xb is unused).
ContactLoads contactLoads(const ContactEvaluation& e, const Eigen::Vector3d& xa, const Eigen::Vector3d& xb);

/// The record of a touching evaluation between a and b (a body or a wall side); its normal is the
/// law's (S / |S|), not the force's direction, which flips when the dashpot pulls.
ContactRecord contactRecord(int a, int b, const ContactEvaluation& e, bool sliding);

}  // namespace lsgrain
