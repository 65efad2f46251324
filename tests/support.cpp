#include "support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <random>
#include <sstream>

namespace test {

lsgrain::Mesh icosphere(int levels)
{
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    lsgrain::Mesh m;
    for (auto v : {Eigen::Vector3d(-1, t, 0), {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
        m.vertices.push_back(v.normalized());
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
            return mid[key] = int(m.vertices.size()) - 1;
        };
        std::vector<std::array<int, 3>> next;
        for (const auto& f : m.triangles) {
            const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
            next.push_back({f[0], a, c});
            next.push_back({f[1], b, a});
            next.push_back({f[2], c, b});
            next.push_back({a, b, c});
        }
        m.triangles = next;
    }
    return m;
}

lsgrain::Mesh box(double a, double b, double c, int n)
{
    lsgrain::Mesh m;
    const Eigen::Vector3d h(a, b, c);
    // For each axis and side, a grid of (n+1)^2 points on the face; faces share no vertices,
    // so weld by exact position afterwards via a map.
    std::map<std::array<double, 3>, int> index;
    auto vid = [&](const Eigen::Vector3d& p) {
        std::array<double, 3> k{p.x(), p.y(), p.z()};
        auto it = index.find(k);
        if (it != index.end()) return it->second;
        m.vertices.push_back(p);
        return index[k] = int(m.vertices.size()) - 1;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side : {-1, 1}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    auto corner = [&](int di, int dj) {
                        Eigen::Vector3d p;
                        p[axis] = side * h[axis];
                        p[u] = h[u] * (-1.0 + 2.0 * (i + di) / n);
                        p[v] = h[v] * (-1.0 + 2.0 * (j + dj) / n);
                        return vid(p);
                    };
                    const int p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
                    // (u, v, axis) is right-handed, so u x v points along +axis.
                    if (side > 0) {
                        m.triangles.push_back({p00, p10, p11});
                        m.triangles.push_back({p00, p11, p01});
                    } else {
                        m.triangles.push_back({p00, p11, p10});
                        m.triangles.push_back({p00, p01, p11});
                    }
                }
        }
    return m;
}

lsgrain::Mesh scaled(lsgrain::Mesh m, const Eigen::Vector3d& s)
{
    for (auto& v : m.vertices) v = v.cwiseProduct(s);
    return m;
}

lsgrain::LoadedMesh asLoaded(const lsgrain::Mesh& m, const std::string& name)
{
    lsgrain::LoadedMesh lm;
    lm.source = name;
    lm.mesh = m;
    lm.report.volume = polyhedral(m, 1).volume;
    return lm;
}

Polyhedral polyhedral(const lsgrain::Mesh& m, int k)
{
    Polyhedral p;
    const Eigen::Vector3d o = m.vertices.front();  // reference point, limits cancellation
    double V = 0;
    Eigen::Vector3d S1 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d S2 = Eigen::Matrix3d::Zero();
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d a = m.vertices[t[0]] - o, b = m.vertices[t[1]] - o, c = m.vertices[t[2]] - o;
        const double v = a.dot(b.cross(c)) / 6.0;  // tetrahedron (0, a, b, c)
        const Eigen::Vector3d s = a + b + c;       // sum of its vertices (0 included)
        V += v;
        S1 += v * s / 4.0;
        // Exact second moment of a tetrahedron: V/20 (sum_k v_k v_k^T + s s^T).
        S2 += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    p.volume = V;
    const Eigen::Vector3d cRel = S1 / V;
    p.centroid = o + cRel;
    const Eigen::Matrix3d C = S2 - V * cRel * cRel.transpose();
    p.inertia = Eigen::Matrix3d::Identity() * C.trace() - C;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(p.inertia);
    p.moments = es.eigenvalues();
    double ax[3];
    for (int i = 0; i < 3; ++i)
        ax[i] = std::sqrt(std::max(0.0, 5.0 * (p.moments[(i + 1) % 3] + p.moments[(i + 2) % 3] - p.moments[i]) / (2.0 * V)));
    std::sort(ax, ax + 3);
    p.flakiness = ax[0] / ax[1];
    p.elongation = ax[1] / ax[2];

    // alpha_p: split each triangle into k x k similar sub-triangles; one point at each centre.
    double A = 0, wsum = 0;
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        const Eigen::Vector3d n = (b - a).cross(c - a);
        const double area = 0.5 * n.norm();
        if (area == 0) continue;
        const Eigen::Vector3d nu = n.normalized();
        const Eigen::Vector3d eu = (b - a) / k, ev = (c - a) / k;
        const double sub = area / (k * k);
        for (int i = 0; i < k; ++i)
            for (int j = 0; i + j < k; ++j) {
                // upright sub-triangle, and the inverted one beside it when it exists
                for (int inv = 0; inv < 2; ++inv) {
                    if (inv && i + j + 1 >= k) continue;
                    const Eigen::Vector3d q = a + eu * (i + (inv ? 2.0 : 1.0) / 3.0) + ev * (j + (inv ? 2.0 : 1.0) / 3.0);
                    const Eigen::Vector3d r = (q - p.centroid).normalized();
                    wsum += sub * std::acos(std::clamp(nu.dot(r), -1.0, 1.0));
                    A += sub;
                }
            }
    }
    p.area = A;
    p.alphaPDeg = wsum / A * 180.0 / M_PI;
    return p;
}

Eigen::Matrix3d rotation(unsigned seed)
{
    std::mt19937 rng(seed);
    double q[4];
    for (double& x : q) x = double(rng()) / rng.max() - 0.5;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

std::string sharedScans()
{
    const std::filesystem::path p = std::filesystem::path(LSGRAIN_SHARED_DIR) / "data" / "scans";
    if (std::filesystem::is_directory(p)) return p.string();
    std::printf("note: %s is absent; skipping tests on real scans\n", p.string().c_str());
    return {};
}

std::string scratchDir(const std::string& name)
{
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("lsgrain-test-" + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d.string();
}

std::string readFile(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace test
