#include "lsgrain/dem/pair_contact.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

double bodyMotion(const Body& b, double boundingRadius, const Eigen::Vector3d& x0, const Eigen::Quaterniond& q0)
{
    const Eigen::Quaterniond d = q0.conjugate() * b.q;
    const double angle = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
    return (b.x - x0).norm() + angle * boundingRadius;
}

double relativeMotion(const Body& a, double radiusA, const Eigen::Vector3d& xa0, const Eigen::Quaterniond& qa0, const Body& b,
                      const Eigen::Vector3d& xb0, const Eigen::Quaterniond& qb0)
{
    // a's body frame -> b's body frame: y_b = q_rel y_a + t, q_rel = qb^-1 qa, t = qb^-1 (xa - xb).
    const Eigen::Vector3d t = b.q.conjugate() * (a.x - b.x), t0 = qb0.conjugate() * (xa0 - xb0);
    const Eigen::Quaterniond d = (qb0.conjugate() * qa0).conjugate() * (b.q.conjugate() * a.q);
    const double angle = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
    return (t - t0).norm() + angle * radiusA;
}

ContactEvaluation evaluateBodyPair(const Shape& sa, const Body& A, const Pose& pa, const Shape& sb, const Body& B, const Pose& pb,
                                   const ContactLaw& law, const PairContactOptions& o, double dt, NodeCache& c, ContactHistory& history)
{
    ContactEvaluation e;
    const NodeWeight weight = law.weight();
    const double margin = o.margin;
    ShapeAccessor accA(sa.grid().tree()), accB(sb.grid().tree());
    // One-direction rule: the smaller body's nodes; equal radii: the smaller centroid (x, y, z).
    const bool firstMaster = sa.boundingRadius() != sb.boundingRadius() ? sa.boundingRadius() < sb.boundingRadius()
                                                                         : std::lexicographical_compare(A.x.data(), A.x.data() + 3, B.x.data(), B.x.data() + 3);
    // How far a's nodes moved in b's frame (and b's in a's) since the lists were built: the lesser of
    // the relative and the summed absolute motions, both bounds (a sheared packing moves together).
    const bool listA = o.bothDirections || firstMaster, listB = o.bothDirections || !firstMaster;
    double movedA = listA ? 1e300 : 0, movedB = listB ? 1e300 : 0;  // a list not in use stays empty
    if (c.nearValid && (o.bothDirections || c.firstIsMaster == firstMaster)) {
        const double absolute = bodyMotion(A, sa.boundingRadius(), c.xa0, c.qa0) + bodyMotion(B, sb.boundingRadius(), c.xb0, c.qb0);
        if (listA) movedA = std::min(absolute, relativeMotion(A, sa.boundingRadius(), c.xa0, c.qa0, B, c.xb0, c.qb0));
        if (listB) movedB = std::min(absolute, relativeMotion(B, sb.boundingRadius(), c.xb0, c.qb0, A, c.xa0, c.qa0));
    }
    if (movedA > 0.9 * margin || movedB > 0.9 * margin) {
        c.firstIsMaster = firstMaster;
        c.nearA.clear(), c.nearB.clear();
        if (listA) e.samples += nearNodesInShape(sa, pa, sb, pb, accB, margin, c.nearA);
        if (listB) e.samples += nearNodesInShape(sb, pb, sa, pa, accA, margin, c.nearB);
        c.xa0 = A.x, c.qa0 = A.q, c.xb0 = B.x, c.qb0 = B.q, c.nearValid = true;
        ++e.rebuilds;
        movedA = movedB = 0;
    }
    // phi changes no faster than the motion (1.2: slack for the trilinear interpolant's slope)
    const double reachA = 1.2 * movedA + 1e-12 * margin, reachB = 1.2 * movedB + 1e-12 * margin;
    const Eigen::Vector3d centre = 0.5 * (A.x + B.x);
    NodeSums ab, ba;
    e.samples += nodesInShape(sa, pa, sb, pb, accB, c.nearA, reachA, weight, centre, ab);
    e.samples += nodesInShape(sb, pb, sa, pa, accA, c.nearB, reachB, weight, centre, ba);
    e.geometry = o.bothDirections ? combinePair(ab, ba, centre) : firstMaster ? oneDirection(ab, true, centre) : oneDirection(ba, false, centre);
    const Eigen::Vector3d& p = e.geometry.point;
    const Eigen::Vector3d vRel = A.v + A.w.cross(p - A.x) - (B.v + B.w.cross(p - B.x));
    const double mEff = sa.mass() * sb.mass() / (sa.mass() + sb.mass());
    e.force = law.force(e.geometry, vRel, mEff, o.friction, dt, history);
    return e;
}

ContactEvaluation evaluateBodyWall(const Shape& sa, const Body& A, const Pose& pa, const Wall& w, const ContactLaw& law, double margin,
                                   double dt, NodeCache& c, ContactHistory& history)
{
    ContactEvaluation e;
    const Eigen::Vector3d q0 = c.nearValid ? c.xb0 : w.point;
    double moved = c.nearValid ? bodyMotion(A, sa.boundingRadius(), c.xa0, c.qa0) + std::abs(w.normal.dot(w.point - q0)) : 1e300;
    if (moved > 0.9 * margin) {
        e.samples += nearNodesToPlane(sa, pa, w.point, w.normal, margin, c.nearA);
        c.xa0 = A.x, c.qa0 = A.q, c.xb0 = w.point, c.nearValid = true;
        ++e.rebuilds;
        moved = 0;
    }
    NodeSums s;
    e.samples += nodesInPlane(sa, pa, w.point, w.normal, c.nearA, 1.0000001 * moved + 1e-12 * margin, law.weight(), A.x, s);
    e.geometry = fromOneSide(s, A.x);
    const Eigen::Vector3d vRel = A.v + A.w.cross(e.geometry.point - A.x) - w.velocity;
    e.force = law.force(e.geometry, vRel, sa.mass(), w.friction, dt, history);
    return e;
}

ContactLoads contactLoads(const ContactEvaluation& e, const Eigen::Vector3d& xa, const Eigen::Vector3d& xb)
{
    const ContactForce& f = e.force;
    const Eigen::Vector3d& c = e.geometry.centre;
    ContactLoads l;
    l.force = f.normal + f.tangential;
    l.torqueA = f.moment + (c - xa).cross(l.force);
    l.torqueB = f.moment + (c - xb).cross(l.force);
    return l;
}

ContactRecord contactRecord(int a, int b, const ContactEvaluation& e, bool sliding)
{
    const ContactGeometry& g = e.geometry;
    const ContactForce& f = e.force;
    const double fnNorm = f.normal.norm(), sNorm = g.S.norm();
    return {a, b, g.point, sNorm > 0 ? Eigen::Vector3d(g.S / sNorm) : fnNorm > 0 ? Eigen::Vector3d(f.normal / fnNorm) : Eigen::Vector3d::UnitZ(),
            f.normal, f.tangential, g.depth, g.count, g.countFirst, sliding};
}

}  // namespace lsgrain
