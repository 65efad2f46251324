#include "lsgrain/micro/fabric.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lsgrain {
namespace {

Eigen::Matrix3d dev(const Eigen::Matrix3d& a) { return a - a.trace() / 3 * Eigen::Matrix3d::Identity(); }
Eigen::Matrix3d sym(const Eigen::Matrix3d& a) { return 0.5 * (a + a.transpose()); }

}  // namespace

double scalarAnisotropy(const Eigen::Matrix3d& A, const Eigen::Matrix3d& s)
{
    const double m = std::sqrt(1.5 * (A.array() * A.array()).sum());
    return (A.array() * s.array()).sum() < 0 ? -m : m;
}

Anisotropy anisotropy(const ContactSnapshot& s)
{
    Anisotropy out;
    const double V = s.volume();
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(), sigmaS = Eigen::Matrix3d::Zero();
    for (const ContactSample& c : s.contacts) {
        if (c.withWall()) continue;
        const Eigen::Vector3d f = c.fn + c.ft, l = -c.branch;  // l = x_a - x_b, along n
        out.phi += c.normal * c.normal.transpose();
        sigma += f * l.transpose() / V;
        sigmaS += f * (l - l.dot(c.normal) * c.normal).transpose() / V;
        ++out.contacts;
    }
    if (out.contacts == 0) return out;
    const double nc = out.contacts;
    out.phi /= nc;
    out.Ac = 7.5 * dev(out.phi);
    Eigen::Matrix3d Hn = Eigen::Matrix3d::Zero(), Ht = Eigen::Matrix3d::Zero(), Hl = Eigen::Matrix3d::Zero();
    for (const ContactSample& c : s.contacts) {
        if (c.withWall()) continue;
        const Eigen::Vector3d& n = c.normal;
        const Eigen::Vector3d f = c.fn + c.ft;
        // 1/(4 pi E(n)); E from the second-order fit can reach 0 for a strongly anisotropic
        // fabric (A_c:nn >= -5/2): floored there, where the fit no longer describes it anyway.
        const double ell = -c.branch.dot(n), fn = f.dot(n), ww = 1 / std::max(1 + n.dot(out.Ac * n), 0.05);
        const Eigen::Vector3d gt = ell * (f - fn * n);
        Hn += ww * ell * fn * n * n.transpose() / nc;
        Ht += ww * gt * n.transpose() / nc;
        Hl += ww * ell * n * n.transpose() / nc;
    }
    out.g0 = Hn.trace(), out.l0 = Hl.trace();
    if (out.g0 != 0) out.An = 7.5 * dev(Hn) / out.g0, out.At = 5 * dev(sym(Ht)) / out.g0;
    if (out.l0 != 0) out.Al = 7.5 * dev(Hl) / out.l0;
    const Eigen::Matrix3d &Ac = out.Ac, &An = out.An, &At = out.At, I = Eigen::Matrix3d::Identity();
    const double acan = (Ac.array() * An.array()).sum(), acat = (Ac.array() * At.array()).sum();
    out.C = 2.0 / 35 * ((acan - acat) * I + 2 * (Ac * An + An * Ac) + 1.5 * (Ac * At + At * Ac));
    // Loading directions and p from the stress of Eq. 7 (body contacts).
    const Eigen::Matrix3d ss = sym(sigma);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(ss);
    const Eigen::Vector3d e1 = es.eigenvectors().col(2), e3 = es.eigenvectors().col(0);
    auto along = [&](const Eigen::Matrix3d& X) { return e1.dot(X * e1) - e3.dot(X * e3); };
    const double p = ss.trace() / 3;
    if (p == 0) return out;
    out.qOverP = (es.eigenvalues()[2] - es.eigenvalues()[0]) / p;
    const double scale = nc * out.g0 / (3 * V) / p;
    out.a_c = scale * 0.4 * along(Ac), out.a_n = scale * 0.4 * along(An), out.a_t = scale * 0.6 * along(At);
    out.a_cf = scale * along(out.C), out.a_s = along(sym(sigmaS)) / p;
    const Eigen::Matrix3d sd = dev(ss);
    out.abar_c = scalarAnisotropy(Ac, sd), out.abar_n = scalarAnisotropy(An, sd), out.abar_t = scalarAnisotropy(At, sd);
    out.abar_l = scalarAnisotropy(out.Al, sd);
    return out;
}

}  // namespace lsgrain
