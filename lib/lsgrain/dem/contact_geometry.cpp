#include "lsgrain/dem/contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

// The penetrating nodes of one query, added to the sums in node order: which nodes a node list
// holds, and in what order, depends on when it was built; the penetrating ones do not. So a
// contact's sums are a function of the poses alone, bit for bit, in every host (Simulation, the LIGGGHTS pair style).
class Penetrating {
public:
    void add(std::uint32_t index, double w, double d, const Eigen::Vector3d& n, const Eigen::Vector3d& p)
    {
        if (size_ < kFixed) fixed_[size_++] = {index, w, d, n, p};
        else {
            if (more_.empty()) more_.assign(fixed_, fixed_ + kFixed);
            more_.push_back({index, w, d, n, p});
            ++size_;
        }
    }
    void addTo(NodeSums& out, const Eigen::Vector3d& c)
    {
        Item* items = more_.empty() ? fixed_ : more_.data();
        std::sort(items, items + size_, [](const Item& x, const Item& y) { return x.index < y.index; });
        for (std::size_t k = 0; k < size_; ++k) addNode(out, items[k].w, items[k].d, items[k].n, items[k].p, c);
    }

private:
    struct Item {
        std::uint32_t index;
        double w, d;
        Eigen::Vector3d n, p;
    };
    static constexpr std::size_t kFixed = 64;
    Item fixed_[kFixed];
    std::vector<Item> more_;
    std::size_t size_ = 0;
};

}  // namespace

long nodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB, const NodeList& list,
                  double moved, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out)
{
    // a's body frame -> b's index space in one affine map; index gradients -> world normals in another.
    const Eigen::Matrix3d M = b.indexMatrix() * pb.R.transpose() * pa.R, N = pb.R * b.indexMatrix().transpose();
    const Eigen::Vector3d m = b.indexMatrix() * (pb.R.transpose() * (pa.x - pb.x)) + b.indexOffset();
    const auto& nodes = a.nodes();
    double phi;
    Eigen::Vector3d g;
    long samples = 0;
    Penetrating in;
    for (const NearNode& nn : list) {
        if (nn.gap >= moved) break;
        const SurfaceNode& node = nodes[nn.index];
        ++samples;
        if (!sampleIndex(b, accB, M * node.x + m, phi, g, true)) {
            if (phi < 0) out.deep = true;
            continue;
        }
        if (phi >= 0) continue;
        const Eigen::Vector3d n = N * g;
        const double gn = n.norm();
        if (!(gn > 0)) continue;
        in.add(nn.index, weight == NodeWeight::area ? node.area : 1.0, -phi, n / gn, pa.x + pa.R * node.x);
    }
    in.addTo(out, c);
    return samples;
}

long nodesInPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n, const NodeList& list,
                  double moved, NodeWeight weight, const Eigen::Vector3d& c, NodeSums& out)
{
    const auto& nodes = a.nodes();
    long samples = 0;
    Penetrating in;
    for (const NearNode& nn : list) {
        if (nn.gap >= moved) break;
        const Eigen::Vector3d p = pa.x + pa.R * nodes[nn.index].x;
        const double h = n.dot(p - q);
        ++samples;
        if (h >= 0) continue;
        in.add(nn.index, weight == NodeWeight::area ? nodes[nn.index].area : 1.0, -h, n, p);
    }
    in.addTo(out, c);
    return samples;
}

namespace {
void sortByGap(NodeList& l)
{
    std::sort(l.begin(), l.end(), [](const NearNode& x, const NearNode& y) { return x.gap < y.gap || (x.gap == y.gap && x.index < y.index); });
}
}  // namespace

long nearNodesInShape(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, ShapeAccessor& accB, double margin,
                      NodeList& out)
{
    out.clear();
    long samples = 0;
    const Eigen::Matrix3d T = pb.R.transpose() * pa.R;
    const Eigen::Vector3d t = pb.R.transpose() * (pa.x - pb.x);
    const double reach = b.boundingRadius() + margin, band = double(b.grid().background());
    if (t.norm() > reach + a.boundingRadius()) return 0;
    const auto& nodes = a.nodes();
    const auto& tree = a.clusters();
    double phi;
    Eigen::Vector3d g;
    int stack[64], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const NodeCluster& c = tree[std::size_t(stack[--top])];
        const Eigen::Vector3d yc = T * c.centre + t;
        if (yc.norm() > reach + c.radius) continue;
        // phi at the centre bounds the distance of every node of the cluster (phi is a distance in
        // the band, and off it the background is a lower bound); 1.2: slack for the interpolation.
        if (1.2 * c.radius + margin < band) {
            sampleShape(b, accB, yc, phi, g, false);
            ++samples;
            if (phi >= margin + 1.2 * c.radius) continue;
        }
        if (c.left >= 0) {
            stack[top++] = c.left;
            stack[top++] = c.right;
            continue;
        }
        for (std::uint32_t i = c.begin; i < c.end; ++i) {
            const Eigen::Vector3d y = T * nodes[i].x + t;
            if (y.squaredNorm() > reach * reach) continue;
            sampleShape(b, accB, y, phi, g, false);  // off the band phi is the background: +-(band width) bounds |distance|
            ++samples;
            if (phi < margin) out.push_back({i, float(phi)});
        }
    }
    sortByGap(out);
    return samples;
}

long nearNodesToPlane(const Shape& a, const Pose& pa, const Eigen::Vector3d& q, const Eigen::Vector3d& n, double margin,
                      NodeList& out)
{
    out.clear();
    long samples = 0;
    if (n.dot(pa.x - q) > a.boundingRadius() + margin) return 0;
    const auto& nodes = a.nodes();
    const auto& tree = a.clusters();
    int stack[64], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const NodeCluster& c = tree[std::size_t(stack[--top])];
        ++samples;
        if (n.dot(pa.x + pa.R * c.centre - q) >= margin + c.radius) continue;
        if (c.left >= 0) {
            stack[top++] = c.left;
            stack[top++] = c.right;
            continue;
        }
        samples += long(c.end - c.begin);
        for (std::uint32_t i = c.begin; i < c.end; ++i) {
            const double h = n.dot(pa.x + pa.R * nodes[i].x - q);
            if (h < margin) out.push_back({i, float(h)});
        }
    }
    sortByGap(out);
    return samples;
}

ContactGeometry combinePair(const NodeSums& ab, const NodeSums& ba, const Eigen::Vector3d& c)
{
    ContactGeometry g;
    g.centre = c;
    g.count = ab.count + ba.count;
    g.countFirst = ab.count;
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

ContactGeometry oneDirection(const NodeSums& s, bool firstNodes, const Eigen::Vector3d& c)
{
    ContactGeometry g = fromOneSide(s, c);
    if (!firstNodes) g.S = -g.S, g.M = -g.M, g.countFirst = 0;
    return g;
}

ContactGeometry fromOneSide(const NodeSums& s, const Eigen::Vector3d& c)
{
    ContactGeometry g;
    g.centre = c;
    g.count = g.countFirst = s.count;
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
