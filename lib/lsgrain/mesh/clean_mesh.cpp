#include "lsgrain/mesh/clean_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <numeric>
#include <unordered_map>

namespace lsgrain {
namespace {

struct PosKey {
    double x, y, z;
    bool operator==(const PosKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PosHash {
    std::size_t operator()(const PosKey& k) const
    {
        std::uint64_t h = 1469598103934665603ull, b;
        for (double d : {k.x, k.y, k.z}) {
            std::memcpy(&b, &d, sizeof b);
            h = (h ^ b) * 1099511628211ull;
        }
        return h;
    }
};

/// One use of an undirected edge by a triangle: the edge (lo, hi), the triangle, and whether
/// the triangle traverses it as lo -> hi.
struct EdgeUse {
    std::uint64_t key;
    int tri;
    bool forward;
};

std::vector<EdgeUse> edgeUses(const std::vector<std::array<int, 3>>& tris)
{
    std::vector<EdgeUse> uses;
    uses.reserve(tris.size() * 3);
    for (int t = 0; t < static_cast<int>(tris.size()); ++t)
        for (int e = 0; e < 3; ++e) {
            const auto a = static_cast<std::uint32_t>(tris[t][e]);
            const auto b = static_cast<std::uint32_t>(tris[t][(e + 1) % 3]);
            const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            uses.push_back({key, t, a < b});
        }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& l, const EdgeUse& r) {
        return l.key != r.key ? l.key < r.key : l.tri < r.tri;
    });
    return uses;
}

double shellVolume(const Mesh& m, const std::vector<int>& shell)
{
    Mesh s;
    s.vertices = m.vertices;
    for (int t : shell) s.triangles.push_back(m.triangles[t]);
    return signedVolume(s);
}


void checkSoup(const Mesh& soup, const std::string& name)
{
    if (soup.triangles.empty()) throw Error(name + ": mesh has no triangles");
    for (std::size_t i = 0; i < soup.vertices.size(); ++i)
        if (!soup.vertices[i].allFinite())
            throw Error(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or Inf)");
}

/// Welds bit-identical positions (STL stores each triangle's corners separately) and drops the
/// triangles that then repeat a vertex.
Mesh weld(const Mesh& soup, const std::string& name, MeshReport& report)
{
    Mesh m;
    std::vector<int> remap(soup.vertices.size());
    std::unordered_map<PosKey, int, PosHash> index;
    index.reserve(soup.vertices.size());
    for (std::size_t i = 0; i < soup.vertices.size(); ++i) {
        const auto& v = soup.vertices[i];
        const PosKey k{v.x() + 0.0, v.y() + 0.0, v.z() + 0.0};  // +0.0 folds -0 into 0
        auto [it, fresh] = index.emplace(k, static_cast<int>(m.vertices.size()));
        if (fresh) m.vertices.push_back(v);
        remap[i] = it->second;
    }
    for (const auto& t : soup.triangles) {
        for (int c : t)
            if (c < 0 || c >= static_cast<int>(soup.vertices.size()))
                throw Error(name + ": triangle refers to a vertex that does not exist");
        const std::array<int, 3> w{remap[t[0]], remap[t[1]], remap[t[2]]};
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
            ++report.degenerateDropped;
            continue;
        }
        const Eigen::Vector3d n = (m.vertices[w[1]] - m.vertices[w[0]]).cross(m.vertices[w[2]] - m.vertices[w[0]]);
        if (n.squaredNorm() == 0.0) ++report.zeroAreaKept;
        m.triangles.push_back(w);
    }
    if (m.triangles.empty()) throw Error(name + ": every triangle has zero area");
    return m;
}

using TriangleNeighbours = std::vector<std::vector<std::pair<int, bool>>>;  // per triangle: (neighbour, consistent)

/// The triangles across each manifold edge; refuses an open mesh, warns of non-manifold edges.
TriangleNeighbours edgeNeighbours(const Mesh& m, const std::string& name, MeshReport& report, const WarningSink& warnings)
{
    const auto uses = edgeUses(m.triangles);
    TriangleNeighbours nbr(m.triangles.size());
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key) ++j;
        const std::size_t n = j - i;
        if (n == 1) ++report.boundaryEdges;
        else if (n > 2) ++report.nonManifoldEdges;
        else {
            const bool consistent = uses[i].forward != uses[i + 1].forward;
            nbr[uses[i].tri].push_back({uses[i + 1].tri, consistent});
            nbr[uses[i + 1].tri].push_back({uses[i].tri, consistent});
        }
        i = j;
    }
    if (report.boundaryEdges > 0)
        throw Error(name + ": mesh is open: " + std::to_string(report.boundaryEdges) +
                    " boundary edges (holes); close them before import");
    if (report.nonManifoldEdges > 0)
        warn(warnings, name + ": " + std::to_string(report.nonManifoldEdges) + " non-manifold edges");
    return nbr;
}

struct Shells {
    std::vector<std::vector<int>> triangles;  ///< per shell
    std::vector<int> shellOf;                 ///< per triangle
};

/// Edge-connected shells, each made consistently wound by flipping the minority of its triangles.
Shells orientShells(Mesh& m, const TriangleNeighbours& nbr, const std::string& name, MeshReport& report, const WarningSink& warnings)
{
    Shells s;
    s.shellOf.assign(m.triangles.size(), -1);
    std::vector<char> flip(m.triangles.size(), 0);  // against the shell's seed
    for (int seed = 0; seed < static_cast<int>(m.triangles.size()); ++seed) {
        if (s.shellOf[seed] >= 0) continue;
        const int id = static_cast<int>(s.triangles.size());
        s.triangles.emplace_back();
        std::deque<int> queue{seed};
        s.shellOf[seed] = id;
        while (!queue.empty()) {
            const int t = queue.front();
            queue.pop_front();
            s.triangles[id].push_back(t);
            for (auto [u, consistent] : nbr[t]) {
                if (s.shellOf[u] >= 0) continue;
                s.shellOf[u] = id;
                flip[u] = consistent ? flip[t] : !flip[t];
                queue.push_back(u);
            }
        }
    }
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        if (flip[t]) std::swap(m.triangles[t][1], m.triangles[t][2]);
    // Flip the minority so that the fewest triangles change within each shell.
    for (auto& shell : s.triangles) {
        std::size_t nflip = 0;
        for (int t : shell) nflip += flip[t];
        if (2 * nflip > shell.size()) {
            for (int t : shell) std::swap(m.triangles[t][1], m.triangles[t][2]);
            nflip = shell.size() - nflip;
        }
        report.reorientedTriangles += nflip;
    }
    if (report.reorientedTriangles > 0)
        warn(warnings, name + ": " + std::to_string(report.reorientedTriangles) +
                           " triangles wound against their neighbours were flipped");
    return s;
}

/// Classifies the shells against the largest (the main body, turned outward): voids inside it
/// (wound inward), stray shells outside it (dropped: keep 0), or an error for a second body.
std::vector<char> classifyShells(Mesh& m, const std::vector<std::vector<int>>& shells, const std::string& name, const CleanOptions& options,
                                 MeshReport& report, const WarningSink& warnings)
{
    std::vector<double> vol(shells.size());
    for (std::size_t s = 0; s < shells.size(); ++s) vol[s] = shellVolume(m, shells[s]);
    std::vector<std::size_t> order(shells.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return std::abs(vol[a]) > std::abs(vol[b]); });
    const std::size_t main = order.front();
    const auto [lo, hi] = boundingBox(m);
    const double diag = (hi - lo).norm();
    if (std::abs(vol[main]) <= 1e-12 * diag * diag * diag)
        throw Error(name + ": mesh encloses no volume (flat or degenerate)");
    if (vol[main] < 0.0) {
        report.insideOutFlipped = true;
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
        for (auto& v : vol) v = -v;
        warn(warnings, name + ": inside-out winding (negative signed volume): flipped");
    }
    std::vector<std::array<int, 3>> mainTris;
    for (int t : shells[main]) mainTris.push_back(m.triangles[t]);

    std::vector<char> keep(shells.size(), 1);
    for (std::size_t k = 1; k < order.size(); ++k) {
        const std::size_t s = order[k];
        const auto& t0 = m.triangles[shells[s].front()];
        const Eigen::Vector3d probe = (m.vertices[t0[0]] + m.vertices[t0[1]] + m.vertices[t0[2]]) / 3.0;
        if (windingNumber(m, mainTris, probe) > 0.5) {
            ++report.voidShells;
            if (vol[s] > 0.0) {
                for (int t : shells[s]) std::swap(m.triangles[t][1], m.triangles[t][2]);
                warn(warnings, name + ": void shell wound outward: flipped to enclose empty space");
            }
        } else if (std::abs(vol[s]) < options.strayShellFraction * vol[main]) {
            keep[s] = 0;
            ++report.strayShellsDropped;
        } else {
            throw Error(name + ": mesh holds several separate bodies (a second shell has " +
                        num(100.0 * std::abs(vol[s]) / vol[main]) +
                        " % of the main body's volume); give one particle per file");
        }
    }
    if (report.strayShellsDropped > 0)
        warn(warnings, name + ": dropped " + std::to_string(report.strayShellsDropped) +
                           " stray shell(s) outside the main body, each under " +
                           num(100.0 * options.strayShellFraction) + " % of its volume");
    return keep;
}

/// The kept shells' triangles and the vertices they use, in first-use order.
Mesh compactShells(const Mesh& m, const std::vector<int>& shellOf, const std::vector<char>& keep)
{
    Mesh out;
    std::vector<int> newIndex(m.vertices.size(), -1);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        if (!keep[shellOf[t]]) continue;
        std::array<int, 3> tri;
        for (int c = 0; c < 3; ++c) {
            int& ni = newIndex[m.triangles[t][c]];
            if (ni < 0) {
                ni = static_cast<int>(out.vertices.size());
                out.vertices.push_back(m.vertices[m.triangles[t][c]]);
            }
            tri[c] = ni;
        }
        out.triangles.push_back(tri);
    }
    return out;
}

}  // namespace

double windingNumber(const Mesh& mesh, const std::vector<std::array<int, 3>>& tris,
                     const Eigen::Vector3d& p)
{
    // Van Oosterom & Strackee (1983) solid angle of each triangle seen from p.
    double omega = 0.0;
    for (const auto& t : tris) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p,
                              c = mesh.vertices[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        omega += 2.0 * std::atan2(num, den);
    }
    return omega / (4.0 * M_PI);
}

void validate(const CleanOptions& options)
{
    const double f = options.strayShellFraction;
    if (!(f >= 0.0 && f < 1.0))
        throw Error("stray-shell fraction " + num(f) + " is out of range (0 to below 1 of the main body's volume)");
}

Mesh cleanMesh(const Mesh& soup, const std::string& name, const CleanOptions& options,
               MeshReport& report, const WarningSink& warnings)
{
    validate(options);
    report = MeshReport{};
    report.inputVertices = soup.vertices.size();
    report.inputTriangles = soup.triangles.size();
    checkSoup(soup, name);
    Mesh m = weld(soup, name, report);
    const TriangleNeighbours nbr = edgeNeighbours(m, name, report, warnings);
    const Shells shells = orientShells(m, nbr, name, report, warnings);
    const std::vector<char> keep = classifyShells(m, shells.triangles, name, options, report, warnings);
    Mesh out = compactShells(m, shells.shellOf, keep);
    report.weldedVertices = out.vertices.size();
    report.shells = shells.triangles.size() - report.strayShellsDropped;
    report.volume = signedVolume(out);
    if (!(report.volume > 0.0)) throw Error(name + ": mesh encloses no material (voids exceed the body)");
    return out;
}

}  // namespace lsgrain
