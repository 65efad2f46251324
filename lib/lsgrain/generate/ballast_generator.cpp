#include "lsgrain/generate/ballast_generator.h"

#include "lsgrain/error.h"
#include "lsgrain/mesh/load_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace lsgrain {
namespace {

using Vec = Eigen::Vector3d;
using Polygon = std::vector<Vec>;  // convex, counter-clockwise seen from outside

/// Uniform in [0,1) from the top 53 bits of the raw output (platform independent).
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform(rng); }

/// Uniform unit direction, by rejection from the cube (no transcendental functions).
Vec direction(std::mt19937_64& rng)
{
    for (;;) {
        const Vec p(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        const double r2 = p.squaredNorm();
        if (r2 > 1e-6 && r2 <= 1.0) return p / std::sqrt(r2);
    }
}

/// Order the points of a convex planar polygon counter-clockwise about the outward normal n
/// (half-plane + cross-product comparator: exact for points in convex position).
void orderPolygon(Polygon& poly, const Vec& n)
{
    Vec c = Vec::Zero();
    for (const Vec& p : poly) c += p;
    c /= double(poly.size());
    const int k = std::abs(n.x()) < std::abs(n.y()) ? (std::abs(n.x()) < std::abs(n.z()) ? 0 : 2)
                                                    : (std::abs(n.y()) < std::abs(n.z()) ? 1 : 2);
    const Vec u = n.cross(Vec::Unit(k)).normalized(), v = n.cross(u);  // u x v = n
    auto half = [](double x, double y) { return y < 0 || (y == 0 && x < 0); };
    std::sort(poly.begin(), poly.end(), [&](const Vec& a, const Vec& b) {
        const double ax = (a - c).dot(u), ay = (a - c).dot(v), bx = (b - c).dot(u), by = (b - c).dot(v);
        if (half(ax, ay) != half(bx, by)) return !half(ax, ay);
        return ax * by - ay * bx > 0;
    });
}

bool lexLess(const Vec& a, const Vec& b)
{
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

/// Clip the convex polyhedron `faces` by the half-space n.x <= d; add the cap face.
/// Points within eps of the plane count as on it. Edge/plane intersections are computed from
/// the endpoints in a canonical order, so the two faces sharing an edge get the same point.
void clip(std::vector<Polygon>& faces, const Vec& n, double d, double eps)
{
    std::vector<Polygon> out;
    Polygon cap;
    auto addCap = [&](const Vec& p) {
        if (std::find(cap.begin(), cap.end(), p) == cap.end()) cap.push_back(p);
    };
    for (const Polygon& f : faces) {
        Polygon g;
        for (std::size_t i = 0; i < f.size(); ++i) {
            Vec p = f[i], q = f[(i + 1) % f.size()];
            double sp = n.dot(p) - d, sq = n.dot(q) - d;
            if (sp <= eps) g.push_back(p);
            if (std::abs(sp) <= eps) addCap(p);
            if ((sp < -eps && sq > eps) || (sp > eps && sq < -eps)) {
                if (lexLess(q, p)) std::swap(p, q), std::swap(sp, sq);
                const Vec x = p + (sp / (sp - sq)) * (q - p);
                g.push_back(x);
                addCap(x);
            }
        }
        if (g.size() >= 3) out.push_back(std::move(g));
    }
    if (cap.size() >= 3) {
        orderPolygon(cap, n);
        out.push_back(std::move(cap));
    }
    faces = std::move(out);
}

/// Exact convex polyhedron: box [-h, h] clipped by the planes n_k.x <= d_k.
std::vector<Polygon> polyhedron(const Vec& h, const std::vector<std::pair<Vec, double>>& planes)
{
    std::vector<Polygon> faces;
    for (int axis = 0; axis < 3; ++axis)
        for (double s : {-1.0, 1.0}) {
            Polygon f;
            for (double a : {-1.0, 1.0})
                for (double b : {-1.0, 1.0}) {
                    Vec p;
                    p[axis] = s * h[axis];
                    p[(axis + 1) % 3] = a * h[(axis + 1) % 3];
                    p[(axis + 2) % 3] = b * h[(axis + 2) % 3];
                    f.push_back(p);
                }
            orderPolygon(f, s * Vec::Unit(axis));
            faces.push_back(f);
        }
    const double eps = 1e-10 * h.maxCoeff();
    for (const auto& [n, d] : planes) clip(faces, n, d, eps);
    return faces;
}

/// Welded triangulation of the faces (shared points are bit-identical by construction): a fan
/// about each face's vertex mean, n triangles per n-gon, better shaped than a fan from a corner.
Mesh triangulate(const std::vector<Polygon>& faces)
{
    Mesh m;
    std::map<std::tuple<double, double, double>, int> index;
    for (const Polygon& f : faces) {
        std::vector<int> ids;
        Vec mean = Vec::Zero();
        for (const Vec& p : f) {
            auto [it, fresh] = index.emplace(std::make_tuple(p.x(), p.y(), p.z()), int(m.vertices.size()));
            if (fresh) m.vertices.push_back(p);
            ids.push_back(it->second);
            mean += p;
        }
        const int centre = int(m.vertices.size());
        m.vertices.push_back(mean / double(f.size()));
        for (std::size_t i = 0; i < ids.size(); ++i)
            m.triangles.push_back({centre, ids[i], ids[(i + 1) % ids.size()]});
    }
    return m;
}

/// Split every triangle in four by its edge midpoints, shared between neighbours.
void subdivide(Mesh& m)
{
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
        auto [it, fresh] = mid.emplace(std::minmax(a, b), int(m.vertices.size()));
        if (fresh) m.vertices.push_back(0.5 * (m.vertices[a] + m.vertices[b]));
        return it->second;
    };
    std::vector<std::array<int, 3>> tris;
    tris.reserve(4 * m.triangles.size());
    for (const auto& [a, b, c] : m.triangles) {
        const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        tris.push_back({a, ab, ca});
        tris.push_back({ab, b, bc});
        tris.push_back({ca, bc, c});
        tris.push_back({ab, bc, ca});
    }
    m.triangles = std::move(tris);
}

/// Volume centroid by the divergence theorem (tetrahedra from the origin).
Vec volumeCentroid(const Mesh& m)
{
    Vec s = Vec::Zero();
    double v6 = 0;
    for (const auto& [a, b, c] : m.triangles) {
        const Vec &pa = m.vertices[a], &pb = m.vertices[b], &pc = m.vertices[c];
        const double d = pa.dot(pb.cross(pc));
        v6 += d;
        s += d * (pa + pb + pc);
    }
    return s / (4.0 * v6);
}

/// True when c lies strictly inside every triangle's plane (the mesh is star-shaped about c).
bool starShaped(const Mesh& m, const Vec& c)
{
    for (const auto& [a, b, t] : m.triangles) {
        const Vec n = (m.vertices[b] - m.vertices[a]).cross(m.vertices[t] - m.vertices[a]);
        if (!(n.dot(c - m.vertices[a]) < 0)) return false;
    }
    return true;
}

BallastParticle makeParticle(std::mt19937_64& rng, const BallastOptions& o)
{
    BallastParticle p;
    p.deq = sampleGradingDiameter(uniform(rng), o.dMin, o.dMax);

    // Ellipsoid semi-axes (1, E, E F) and the cutting planes tangent to it times f.
    const double E = uniform(rng, 0.55, 1.0), F = uniform(rng, 0.55, 1.0);
    const Vec axes(1.0, E, E * F);
    std::vector<std::pair<Vec, double>> planes;
    for (int k = 0; k < o.planes; ++k) {
        const Vec n = direction(rng);
        const double support = n.cwiseProduct(axes).norm();
        planes.emplace_back(n, uniform(rng, 0.85, 1.0) * support);
    }
    Mesh m = triangulate(polyhedron(1.1 * axes, planes));
    for (int s = 0; s < o.subdivisions; ++s) subdivide(m);

    // Smooth radial perturbation: bumps (1 - r^2/R^2)^3 centred on the ellipsoid surface.
    const Vec c = volumeCentroid(m);
    const double D = std::cbrt(6.0 * signedVolume(m) / M_PI), R = 0.75 * D, amp = o.roughness * D;
    const int nb = 6 + int(rng() % 5);
    std::vector<std::pair<Vec, double>> bumps;
    for (int k = 0; k < nb; ++k) {
        const Vec centre = c + direction(rng).cwiseProduct(axes);
        bumps.emplace_back(centre, uniform(rng, -1.0, 1.0) * amp);
    }
    std::vector<double> delta(m.vertices.size(), 0.0);
    double peak = 0;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        for (const auto& [centre, a] : bumps) {
            const double q = 1.0 - (m.vertices[i] - centre).squaredNorm() / (R * R);
            if (q > 0) delta[i] += a * q * q * q;
        }
        peak = std::max(peak, std::abs(delta[i]));
    }
    double gain = peak > amp ? amp / peak : 1.0;
    if (amp > 0) {
        const std::vector<Vec> base = m.vertices;
        for (int attempt = 0; attempt < 20; ++attempt, gain *= 0.5) {
            for (std::size_t i = 0; i < base.size(); ++i) {
                const Vec r = base[i] - c;
                m.vertices[i] = base[i] + (gain * delta[i] / r.norm()) * r;
            }
            if (starShaped(m, c)) break;
            m.vertices = base;  // stays exactly convex if every attempt fails
        }
    }

    // Volume centroid to the origin, then scale to the drawn D_eq.
    transform(m, Eigen::Matrix3d::Identity(), -volumeCentroid(m));
    const double scale = p.deq / std::cbrt(6.0 * signedVolume(m) / M_PI);
    for (Vec& v : m.vertices) v *= scale;
    p.mesh = std::move(m);
    return p;
}

}  // namespace

double sampleGradingDiameter(double u, double dMin, double dMax)
{
    static const double knotMm[] = {22.4, 31.5, 40.0, 50.0, 63.0};
    static const double passing[] = {0.0, 0.10, 0.40, 0.75, 1.0};
    if (!(dMin > 0) || !(dMax >= dMin) || !std::isfinite(dMax))
        throw Error("sampleGradingDiameter: need 0 < dMin <= dMax");
    u = std::clamp(u, 0.0, 1.0);
    int k = 0;
    while (k < 3 && u >= passing[k + 1]) ++k;
    // Position in [0,1] along log(d) of the standard curve, then mapped onto [dMin, dMax].
    const double t = (u - passing[k]) / (passing[k + 1] - passing[k]);
    const double span = std::log(knotMm[4] / knotMm[0]);
    const double s0 = std::log(knotMm[k] / knotMm[0]) / span, s1 = std::log(knotMm[k + 1] / knotMm[0]) / span;
    return dMin * std::pow(dMax / dMin, s0 + t * (s1 - s0));
}

std::vector<BallastParticle> generateBallast(const BallastOptions& o)
{
    if (o.count < 0) throw Error("generateBallast: count must be >= 0");
    if (!(o.dMin > 0) || !(o.dMax >= o.dMin) || !std::isfinite(o.dMax))
        throw Error("generateBallast: need 0 < dMin <= dMax");
    if (!(o.dMin >= kMinParticleDiameter && o.dMax <= kMaxParticleDiameter))
        throw Error("generateBallast: diameters " + num(o.dMin) + " to " + num(o.dMax) + " m are not particle sizes (" +
                    num(kMinParticleDiameter) + " to " + num(kMaxParticleDiameter) + " m)");
    if (o.planes < 0) throw Error("generateBallast: planes must be >= 0");
    if (o.subdivisions < 0 || o.subdivisions > 6)
        throw Error("generateBallast: subdivisions must be in 0..6");
    if (!(o.roughness >= 0 && o.roughness <= 0.1))
        throw Error("generateBallast: roughness must be in 0..0.1");

    std::mt19937_64 master(o.seed);
    std::vector<BallastParticle> out;
    out.reserve(o.count);
    for (int i = 0; i < o.count; ++i) {
        std::mt19937_64 rng(master());  // one stream per particle
        out.push_back(makeParticle(rng, o));
    }
    return out;
}

}  // namespace lsgrain
