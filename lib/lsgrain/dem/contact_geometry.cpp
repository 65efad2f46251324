#include "lsgrain/dem/contact_geometry.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {
namespace {

void addNode(NodeSums& out, double w, double d, const Eigen::Vector3d& n, const Eigen::Vector3d& p, const Eigen::Vector3d& c)
{
    const double wd = w * d;
    out.S += wd * n;
    out.M += wd * (p - c).cross(n);
    out.P += wd * p;
    out.W += w;
    out.WD += wd;
    out.WDD += wd * d;
    out.depth = std::max(out.depth, d);
    ++out.count;
}

}  // namespace

void nodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB,
                  const std::vector<std::uint32_t>& idx, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out)
{
    const Eigen::Matrix3d T = pb.R.transpose() * pa.R;  // a's body frame -> b's body frame
    const Eigen::Vector3d t = pb.R.transpose() * (pa.x - pb.x);
    const auto& nodes = a.nodes();
    double phi;
    Eigen::Vector3d g;
    for (const std::uint32_t i : idx) {
        const SurfaceNode& node = nodes[i];
        const Eigen::Vector3d y = T * node.x + t;
        if (!sampleShape(b, accB, y, phi, g)) {
            if (phi < 0) out.deep = true;
            continue;
        }
        if (phi >= 0) continue;
        const double gn = g.norm();
        if (!(gn > 0)) continue;
        addNode(out, weight == NodeWeight::area ? node.area : 1.0, -phi, pb.R * (g / gn), pa.x + pa.R * node.x, c);
    }
}

void nodesInPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n,
                  const std::vector<std::uint32_t>& idx, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out)
{
    const auto& nodes = a.nodes();
    for (const std::uint32_t i : idx) {
        const Eigen::Vector3d p = pa.x + pa.R * nodes[i].x;
        const double h = n.dot(p - q);
        if (h >= 0) continue;
        addNode(out, weight == NodeWeight::area ? nodes[i].area : 1.0, -h, n, p, c);
    }
}

void nearNodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB, double margin,
                      std::vector<std::uint32_t>& out)
{
    out.clear();
    const Eigen::Matrix3d T = pb.R.transpose() * pa.R;
    const Eigen::Vector3d t = pb.R.transpose() * (pa.x - pb.x);
    const double reach = b.boundingRadius() + margin;
    if (t.norm() > reach + a.boundingRadius()) return;
    const auto& nodes = a.nodes();
    double phi;
    Eigen::Vector3d g;
    for (std::uint32_t i = 0; i < std::uint32_t(nodes.size()); ++i) {
        const Eigen::Vector3d y = T * nodes[i].x + t;
        if (y.squaredNorm() > reach * reach) continue;
        sampleShape(b, accB, y, phi, g);  // off the band phi is the background: +-(band width) bounds |distance|
        if (phi < margin) out.push_back(i);
    }
}

void nearNodesToPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n, double margin,
                      std::vector<std::uint32_t>& out)
{
    out.clear();
    if (n.dot(pa.x - q) > a.boundingRadius() + margin) return;
    const auto& nodes = a.nodes();
    for (std::uint32_t i = 0; i < std::uint32_t(nodes.size()); ++i)
        if (n.dot(pa.x + pa.R * nodes[i].x - q) < margin) out.push_back(i);
}

ContactGeometry combinePair(const NodeSums& ab, const NodeSums& ba, const Eigen::Vector3d& c)
{
    ContactGeometry g;
    g.centre = c;
    g.count = ab.count + ba.count;
    g.deep = ab.deep || ba.deep;
    if (g.count == 0) return g;
    g.S = 0.5 * (ab.S - ba.S);
    g.M = 0.5 * (ab.M - ba.M);
    g.W = 0.5 * (ab.W + ba.W);
    g.WDD = 0.5 * (ab.WDD + ba.WDD);
    g.depth = std::max(ab.depth, ba.depth);
    const double wd = ab.WD + ba.WD;
    g.point = wd > 0 ? Eigen::Vector3d((ab.P + ba.P) / wd) : c;
    return g;
}

ContactGeometry fromOneSide(const NodeSums& s, const Eigen::Vector3d& c)
{
    ContactGeometry g;
    g.centre = c;
    g.count = s.count;
    g.deep = s.deep;
    if (g.count == 0) return g;
    g.S = s.S;
    g.M = s.M;
    g.W = s.W;
    g.WDD = s.WDD;
    g.depth = s.depth;
    g.point = s.WD > 0 ? Eigen::Vector3d(s.P / s.WD) : c;
    return g;
}

}  // namespace lsgrain
