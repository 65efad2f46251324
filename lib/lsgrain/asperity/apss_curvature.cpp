#include "lsgrain/asperity/apss_curvature.h"

#include "lsgrain/asperity/jet.h"
#include "lsgrain/asperity/point_grid.h"
#include "lsgrain/error.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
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
};

class Apss {
public:
    Apss(const Mesh& mesh, const ApssOptions& o) : p_(mesh.vertices), n_(vertexNormals(mesh)), o_(o)
    {
        // Vertex radii r_i = d_k / 2 (MeshLab's density estimate, k = 16 with the vertex itself).
        double meanEdge = 0;
        for (const auto& t : mesh.triangles) meanEdge += (p_[t[0]] - p_[t[1]]).norm();
        meanEdge /= double(std::max<std::size_t>(mesh.triangles.size(), 1));
        Eigen::AlignedBox3d box;
        for (const Vec& q : p_) box.extend(q);
        const double diagonal = box.diagonal().norm();
        if (!(diagonal > 0)) throw Error("mesh: all " + std::to_string(p_.size()) + " vertices lie at one point (APSS needs a surface)");
        // The k-nearest search's cell: twice the mean edge, or a share of the extent where the
        // edges are degenerate (a cell of 0 would never grow).
        const double cell = meanEdge > 1e-9 * diagonal ? 2 * meanEdge : diagonal / std::cbrt(double(p_.size()));
        const PointGrid knn(p_, cell);
        r_.resize(p_.size());
        tbb::parallel_for(std::size_t(0), p_.size(), [&](std::size_t i) {
            r_[i] = 0.5 * std::sqrt(knn.kthSquaredDistance(p_[i], o_.radiusNeighbours));
        });
        rMax_ = 0;
        meanR_ = 0;
        for (double r : r_) rMax_ = std::max(rMax_, r), meanR_ += r;
        meanR_ /= double(std::max<std::size_t>(r_.size(), 1));
        if (!(rMax_ > 0))
            throw Error("mesh: every vertex has " + std::to_string(o_.radiusNeighbours - 1) +
                        " others at the same point (no vertex radius for APSS: weld the mesh)");
        h2_.resize(r_.size());
        for (std::size_t i = 0; i < r_.size(); ++i) h2_[i] = std::pow(o_.filterScale * r_[i], 2);
        grid_ = std::make_unique<PointGrid>(p_, 0.5 * o_.filterScale * rMax_);  // half the reach: fewer far candidates
    }

    double meanRadius() const { return meanR_; }

    /// A sample near a vertex: position relative to the vertex, normal, squared support radius.
    struct Sample {
        Vec q, n;
        double h2;
    };
    /// Candidates for every fit near vertex x: all samples within reach() + margin() of it.
    double reach() const { return o_.filterScale * rMax_; }
    double margin() const { return 0.05 * reach(); }  // projection moves a vertex ~0.1 spacing; reach ~10
    void candidates(const Vec& x, std::vector<Sample>& out) const
    {
        out.clear();
        grid_->forEachWithin(x, reach() + margin(), [&](int i, double) {
            out.push_back({p_[i] - x, n_[i], h2_[i]});
        });
    }

    /// f(q, n, h2) with q = sample - origin for the samples whose support holds y: from `cand`
    /// (gathered about `centre`) while y is within the margin of it, else from the grid.
    template<typename F>
    void forEachNear(const Vec& y, const Vec& origin, const std::vector<Sample>* cand, const Vec& centre, F&& f) const
    {
        if (!cand || (y - centre).norm() > margin()) {
            grid_->forEachWithin(y, reach(), [&](int i, double d2) {
                if (d2 < h2_[i]) f(Vec(p_[i] - origin), n_[i], h2_[i], d2);
            });
            return;
        }
        const Vec shift = centre - origin, yc = y - centre;
        for (const Sample& s : *cand) {
            const double d2 = (s.q - yc).squaredNorm();
            if (d2 < s.h2) f(Vec(s.q + shift), s.n, s.h2, d2);
        }
    }

    /// Sphere fitted at x, in coordinates relative to `origin` (the fit is translation invariant;
    /// local coordinates keep the finite differences below free of cancellation).
    Sphere fit(const Vec& x, const Vec& origin, const std::vector<Sample>* cand = nullptr, const Vec& centre = Vec::Zero()) const
    {
        double sw = 0, spn = 0, spp = 0;
        Vec sp = Vec::Zero(), sn = Vec::Zero();
        forEachNear(x, origin, cand, centre, [&](const Vec& q, const Vec& n, double h2, double d2) {
            double w = 1.0 - d2 / h2;
            w = w * w;
            w = w * w;
            sw += w;
            sp += w * q;
            sn += w * n;
            spn += w * n.dot(q);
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

    /// Projection of vertex x onto the APSS surface (MeshLab's iteration); false if it left the domain.
    bool project(const Vec& x, Vec& out, const std::vector<Sample>* cand = nullptr) const
    {
        Vec pos = x;
        const double eps2 = std::pow(meanR_ * o_.projectionAccuracy, 2);
        for (int it = 0; it < o_.maxIterations; ++it) {
            const Sphere s = fit(pos, x, cand, x);  // coordinates relative to x, the candidates' centre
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

    /// Principal curvatures at a surface point x: gradient and Hessian of the MLS potential
    /// f(y) = u0(y) + u(y).y + u4(y)|y|^2 (local coordinates y about x, so y = 0 there) by
    /// carrying the weight derivatives through the closed-form fit (Jet: exact, no step size).
    bool curvatures(const Vec& x, double& k1, double& k2, const std::vector<Sample>* cand = nullptr,
                    const Vec& centre = Vec::Zero()) const
    {
        Jet sw, spn, spp, sp[3], sn[3];
        forEachNear(x, x, cand, centre, [&](const Vec& q, const Vec& n, double h2, double d2) {
            const double t = 1.0 - d2 / h2;
            const Vec dq = -q;  // y - p_i at y = 0
            Jet w;  // w = t^4, t = 1 - |y - p|^2 / h^2
            w.v = t * t * t * t;
            w.g = (-8.0 * t * t * t / h2) * dq;
            w.H = (48.0 * t * t / (h2 * h2)) * dq * dq.transpose() - (8.0 * t * t * t / h2) * Eigen::Matrix3d::Identity();
            sw += w;
            spn += n.dot(q) * w;
            spp += q.squaredNorm() * w;
            for (int a = 0; a < 3; ++a) {
                sp[a] += q[a] * w;
                sn[a] += n[a] * w;
            }
        });
        if (!(sw.v > 0)) return false;
        const Jet inv = inverse(sw);
        Jet bc = Jet::constant(0), bb = Jet::constant(0);
        for (int a = 0; a < 3; ++a) bc += sp[a] * sn[a], bb += sp[a] * sp[a];
        const Jet num = spn - bc * inv, den = spp - bb * inv;
        if (!(den.v > 0)) return false;
        const Jet u4 = (0.5 * o_.sphericalParameter) * (num / den);
        Jet u[3], ub = Jet::constant(0);
        for (int a = 0; a < 3; ++a) {
            u[a] = (sn[a] - 2.0 * (u4 * sp[a])) * inv;
            ub += u[a] * sp[a];
        }
        const Jet u0 = -1.0 * ((ub + u4 * spp) * inv);
        // f at y = 0 with y as a jet: grad f = grad u0 + u, Hess f = Hess u0 + du_j/dy_k + du_k/dy_j + 2 u4 I
        Vec g;
        Eigen::Matrix3d H = u0.H + 2.0 * u4.v * Eigen::Matrix3d::Identity();
        for (int a = 0; a < 3; ++a) {
            g[a] = u0.g[a] + u[a].v;
            H.row(a) += u[a].g.transpose();
            H.col(a) += u[a].g;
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
    std::vector<double> r_, h2_;  // vertex radii; squared support radii (s r_i)^2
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

ApssCurvatures apssCurvatures(const Mesh& mesh, const ApssOptions& options, const Callbacks& cb)
{
    validate(options);
    if (mesh.vertices.size() < std::size_t(options.radiusNeighbours)) throw Error("mesh has " + std::to_string(mesh.vertices.size()) + " vertices, APSS needs at least " + std::to_string(options.radiusNeighbours));
    const Apss apss(mesh, options);
    ApssCurvatures out;
    out.meanRadius = apss.meanRadius();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.k1.assign(mesh.vertices.size(), nan);
    out.k2.assign(mesh.vertices.size(), nan);
    // Blocks of 256 vertices: the stop flag is polled, and progress reported, once a block.
    const std::size_t n = mesh.vertices.size(), block = 256;
    std::atomic<bool> stopped{false};
    std::atomic<std::size_t> done{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, block), [&](const auto& r) {
        if (stopped.load() || cb.stopping()) {
            stopped = true;
            return;
        }
        std::vector<Apss::Sample> cand;
        for (std::size_t v = r.begin(); v != r.end(); ++v) {
            const Vec& x = mesh.vertices[v];
            apss.candidates(x, cand);  // every fit of this vertex reads this list (no hashing)
            Vec p;
            double k1, k2;
            if (apss.project(x, p, &cand) && apss.curvatures(p, k1, k2, &cand, x)) {
                out.k1[v] = k1;
                out.k2[v] = k2;
            }
        }
        const std::size_t k = done += r.size();
        cb.report(Progress{"curvature", "", double(k), double(n), "vertices", -1, ""});
    });
    if (stopped) throw Interrupted("interrupted during the APSS curvatures");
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
