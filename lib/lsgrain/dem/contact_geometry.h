// Node-to-surface contact geometry for LS-DEM (paper section 4.1, Fig. 7). The
// surface nodes of one body, placed in the other body's frame, sample its level set (trilinear,
// through an accessor): a node with phi < 0 penetrates by d = -phi along n = grad phi / |grad phi|
// (world). Sums over the penetrating nodes, each with a weight w (1 per node, or its area), are
// what a contact law needs: S = sum w d n, the moment sum w d (p - c) x n about a reference point c,
// the stiffness weight sum w, the deepest d and an application point. A pair is evaluated in both
// directions and averaged (symmetric rule): the result does not depend on which body is first.
// Units: m, m^2 (area weights).
#pragma once
#include "lsgrain/dem/shape.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace lsgrain {

enum class NodeWeight { unit, area };

/// Placement of a body: world = x + R * body.
struct Pose {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
};

/// Sums over penetrating nodes, as the push on the body that owns the nodes (world frame).
struct NodeSums {
    Eigen::Vector3d S = Eigen::Vector3d::Zero();  ///< sum w d n, m (x weight unit)
    Eigen::Vector3d M = Eigen::Vector3d::Zero();  ///< sum w d (p - c) x n, m^2 (x weight unit)
    Eigen::Vector3d P = Eigen::Vector3d::Zero();  ///< sum w d p, for the application point
    double W = 0;       ///< sum w
    double WD = 0;      ///< sum w d
    double WDD = 0;     ///< sum w d^2 (elastic energy)
    double depth = 0;   ///< deepest d, m
    int count = 0;      ///< penetrating nodes
    bool deep = false;  ///< a node lies inside the other body beyond its narrow band
};

/// Contact geometry of a pair (or body and wall): the push on the first body.
struct ContactGeometry {
    Eigen::Vector3d S = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< application point (world), m
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< c, the moment reference (world), m
    double W = 0, WDD = 0, depth = 0;
    int count = 0;         ///< penetrating nodes, both directions
    int countFirst = 0;    ///< of them, the first body's nodes
    bool deep = false;
    bool touching() const { return count > 0; }
};

/// A node that may touch, with its gap (m, phi or plane distance) when the list was built.
struct NearNode {
    std::uint32_t index = 0;
    float gap = 0;
};
/// Sorted by gap: a node whose gap exceeds the relative motion since the build cannot touch yet.
using NodeList = std::vector<NearNode>;

/// Nodes of `list` with gap < `moved` (m, a bound on the relative motion since the list was built)
/// of shape a (pose pa) against shape b (pose pb): accumulates into `out`. Returns the samples made.
long nodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB, const NodeList& list,
                  double moved, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out);
/// The same against the half-space behind the plane through q with unit normal n (the free side
/// is n·(x - q) > 0).
long nodesInPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n, const NodeList& list,
                  double moved, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out);

/// Nodes of a that may come within `margin` (m) of b's surface: those inside b's bounding sphere
/// grown by margin whose sampled phi (a lower bound of the distance, also off the band) is below it.
/// Whole clusters (Shape::clusters) are skipped by one sample at their centre. Returns the samples made.
long nearNodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB,
                      double margin, NodeList& out);
/// Nodes of a within `margin` of the plane (or behind it). Returns the cluster and node tests made.
long nearNodesToPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n, double margin,
                      NodeList& out);

/// The symmetric rule: the average of "a's nodes in b" and "b's nodes in a" as the push on a.
/// Exact under swapping a and b (each field flips sign bit-exactly).
ContactGeometry combinePair(const NodeSums& aInB, const NodeSums& bInA, const Eigen::Vector3d& c);
/// One direction only, as the push on the first body: `s` holds the first body's nodes in the
/// second (firstNodes) or the second's nodes in the first (then its fields change sign).
ContactGeometry oneDirection(const NodeSums& s, bool firstNodes, const Eigen::Vector3d& c);
/// A body against a wall: one direction only.
ContactGeometry fromOneSide(const NodeSums& s, const Eigen::Vector3d& c);

}  // namespace lsgrain
