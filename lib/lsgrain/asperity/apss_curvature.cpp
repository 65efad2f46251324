#include "lsgrain/asperity/apss_curvature.h"

#include "lsgrain/asperity/point_grid.h"
#include "lsgrain/error.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tbb/parallel_for.h>

namespace lsgrain {
namespace {

using Vec = Eigen::Vector3d;

/// Area-weighted vertex normals (sum of the incident triangles' cross products), unit length.
std::vector<Vec> vertexNormals(const Mesh& m)
{
    std::vector<Vec> n(m.vertices.size(), Vec::Zero());
    for (const auto& t : m.triangles) {
        const Vec c = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        for (int k = 0; k < 3; ++k) n[t[k]] += c;
    }
    for (Vec& v : n) {
        const double l = v.norm();
        if (l > 0) v /= l;
    }
    return n;
}

/// The weighted moments of the neighbourhood of a point and the algebraic sphere fitted to them.
struct Sphere {
    double u0 = 0, u4 = 0;
    Vec u = Vec::Zero();
    bool ok = false;
    double at(const Vec& x) const { return u0 + u.dot(x) + u4 * x.squaredNorm(); }
};

class Apss {
public:
    Apss(const Mesh& mesh, const ApssOptions& o) : p_(mesh.vertices), n_(vertexNormals(mesh)), o_(o)
    {
        // Vertex radii r_i = d_k / 2 (MeshLab's density estimate, k = 16 with the vertex itself).
        double meanEdge = 0;
        for (const auto& t : mesh.triangles) meanEdge += (p_[t[0]] - p_[t[1]]).norm();
        meanEdge /= double(std::max<std::size_t>(mesh.triangles.size(), 1));
        const PointGrid knn(p_, 2 * meanEdge);
        r_.resize(p_.size());
        tbb::parallel_for(std::size_t(0), p_.size(), [&](std::size_t i) {
            r_[i] = 0.5 * std::sqrt(knn.kthSquaredDistance(p_[i], o_.radiusNeighbours));
        });
        rMax_ = 0;
        meanR_ = 0;
        for (double r : r_) rMax_ = std::max(rMax_, r), meanR_ += r;
        meanR_ /= double(std::max<std::size_t>(r_.size(), 1));
        grid_ = std::make_unique<PointGrid>(p_, o_.filterScale * rMax_);
    }

    double meanRadius() const { return meanR_; }

    /// Sphere fitted at x, in coordinates relative to `origin` (the fit is translation invariant;
    /// local coordinates keep the finite differences below free of cancellation).
    Sphere fit(const Vec& x, const Vec& origin) const
    {
        double sw = 0, spn = 0, spp = 0;
        Vec sp = Vec::Zero(), sn = Vec::Zero();
        grid_->forEachWithin(x, o_.filterScale * rMax_, [&](int i, double d2) {
            const double h = o_.filterScale * r_[i];
            if (d2 >= h * h) return;
            double w = 1.0 - d2 / (h * h);
            w = w * w;
            w = w * w;
            const Vec q = p_[i] - origin;
            sw += w;
            sp += w * q;
            sn += w * n_[i];
            spn += w * n_[i].dot(q);
            spp += w * q.squaredNorm();
        });
        Sphere s;
        if (!(sw > 0)) return s;
        const double den = spp - sp.squaredNorm() / sw;
        s.u4 = den > 0 ? o_.sphericalParameter * 0.5 * (spn - sp.dot(sn) / sw) / den : 0.0;
        s.u = (sn - 2.0 * s.u4 * sp) / sw;
        s.u0 = -(s.u.dot(sp) + s.u4 * spp) / sw;
        s.ok = std::isfinite(s.u0) && s.u.allFinite() && std::isfinite(s.u4);
        return s;
    }

    /// MLS potential f(y) = sphere fitted at y, evaluated at y (local coordinates about origin).
    double potential(const Vec& y, const Vec& origin) const { return fit(y, origin).at(y - origin); }

    /// Projection of vertex x onto the APSS surface (MeshLab's iteration); false if it left the domain.
    bool project(const Vec& x, Vec& out) const
    {
        Vec pos = x;
        const double eps2 = std::pow(meanR_ * o_.projectionAccuracy, 2);
        for (int it = 0; it < o_.maxIterations; ++it) {
            const Sphere s = fit(pos, x);  // coordinates relative to x
            if (!s.ok) return false;
            Vec next;
            if (std::abs(s.u4) > 1e-12 * std::max(1.0, s.u.norm())) {
                const Vec c = -s.u / (2.0 * s.u4);
                const double r2 = c.squaredNorm() - s.u0 / s.u4;
                if (!(r2 > 0)) return false;
                const Vec d = -c;  // x - centre, x at the local origin
                if (d.norm() == 0) return false;
                next = x + c + d.normalized() * std::sqrt(r2);
            } else {
                const double l = s.u.norm();
                if (!(l > 0)) return false;
                next = x - s.u * (s.u0 / (l * l));  // closest point of the plane u0 + u.y = 0
            }
            const double step2 = (next - pos).squaredNorm();
            pos = next;
            if (step2 <= eps2) break;
        }
        out = pos;
        return true;
    }

    /// Principal curvatures at a surface point from finite differences of the potential.
    bool curvatures(const Vec& x, double& k1, double& k2) const
    {
        const double h = 0.01 * meanR_;
        const double f0 = potential(x, x);
        double fp[3], fm[3];
        Vec g;
        Eigen::Matrix3d H;
        for (int a = 0; a < 3; ++a) {
            const Vec e = Vec::Unit(a) * h;
            fp[a] = potential(x + e, x);
            fm[a] = potential(x - e, x);
            g[a] = (fp[a] - fm[a]) / (2 * h);
            H(a, a) = (fp[a] - 2 * f0 + fm[a]) / (h * h);
        }
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b) {
                const Vec ea = Vec::Unit(a) * h, eb = Vec::Unit(b) * h;
                const double v = (potential(x + ea + eb, x) - potential(x + ea - eb, x) - potential(x - ea + eb, x) +
                                  potential(x - ea - eb, x)) / (4 * h * h);
                H(a, b) = H(b, a) = v;
            }
        const double gl = g.norm();
        if (!(gl > 0) || !H.allFinite()) return false;
        const Vec nrm = g / gl;
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - nrm * nrm.transpose();
        const Eigen::Matrix3d W = P * H * P / gl;
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (W + W.transpose()));
        // The eigenvector closest to the normal has eigenvalue ~0; the other two are k2 <= k1.
        int normalIdx = 0;
        for (int a = 1; a < 3; ++a)
            if (std::abs(es.eigenvectors().col(a).dot(nrm)) > std::abs(es.eigenvectors().col(normalIdx).dot(nrm))) normalIdx = a;
        double k[2];
        int m = 0;
        for (int a = 0; a < 3; ++a)
            if (a != normalIdx) k[m++] = es.eigenvalues()[a];
        k1 = std::max(k[0], k[1]);
        k2 = std::min(k[0], k[1]);
        return std::isfinite(k1) && std::isfinite(k2);
    }

private:
    const std::vector<Vec>& p_;
    std::vector<Vec> n_;
    ApssOptions o_;
    std::vector<double> r_;
    double rMax_ = 0, meanR_ = 0;
    std::unique_ptr<PointGrid> grid_;
};

}  // namespace

void validate(const ApssOptions& o)
{
    if (!(o.filterScale > 1.0 && o.filterScale <= 100.0)) throw Error("APSS filter scale must lie in (1, 100]");
    if (!(o.sphericalParameter >= 0.0 && o.sphericalParameter <= 1.0)) throw Error("APSS spherical parameter must lie in [0, 1]");
    if (!(o.projectionAccuracy > 0.0 && o.projectionAccuracy < 1.0)) throw Error("APSS projection accuracy must lie in (0, 1)");
    if (o.maxIterations < 1 || o.maxIterations > 1000) throw Error("APSS projection iterations must lie in 1..1000");
    if (o.radiusNeighbours < 2) throw Error("APSS radius neighbours must be at least 2");
}

CurvatureKind curvatureKind(const std::string& name)
{
    if (name == "mean") return CurvatureKind::Mean;
    if (name == "gauss") return CurvatureKind::Gauss;
    if (name == "k1") return CurvatureKind::K1;
    if (name == "k2") return CurvatureKind::K2;
    throw Error("unknown curvature '" + name + "' (mean, gauss, k1 or k2)");
}

double ApssCurvatures::value(std::size_t v, CurvatureKind kind) const
{
    switch (kind) {
    case CurvatureKind::Mean: return k1[v] + k2[v];
    case CurvatureKind::Gauss: return k1[v] * k2[v];
    case CurvatureKind::K1: return k1[v];
    case CurvatureKind::K2: return k2[v];
    }
    return std::numeric_limits<double>::quiet_NaN();
}

ApssCurvatures apssCurvatures(const Mesh& mesh, const ApssOptions& options)
{
    validate(options);
    if (mesh.vertices.size() < std::size_t(options.radiusNeighbours)) throw Error("mesh has too few vertices for APSS");
    const Apss apss(mesh, options);
    ApssCurvatures out;
    out.meanRadius = apss.meanRadius();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.k1.assign(mesh.vertices.size(), nan);
    out.k2.assign(mesh.vertices.size(), nan);
    tbb::parallel_for(std::size_t(0), mesh.vertices.size(), [&](std::size_t v) {
        Vec p;
        double k1, k2;
        if (apss.project(mesh.vertices[v], p) && apss.curvatures(p, k1, k2)) {
            out.k1[v] = k1;
            out.k2[v] = k2;
        }
    });
    return out;
}

double concaveFraction(const ApssCurvatures& c)
{
    std::size_t n = 0, neg = 0;
    for (std::size_t v = 0; v < c.k1.size(); ++v) {
        const double m = c.k1[v] + c.k2[v];
        if (!std::isfinite(m)) continue;
        ++n;
        neg += m < 0;
    }
    return n ? double(neg) / double(n) : 0.0;
}

}  // namespace lsgrain
