#include "lsgrain/dem/contact_law.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

LinearContactLaw::LinearContactLaw(const LinearLawParams& p) : p_(p)
{
    auto positive = [](double v) { return v > 0 && std::isfinite(v); };
    if (p.mode == LinearLawParams::Mode::traction) {
        if (!positive(p.knArea)) throw Error("contact law: kn_area must be positive (N/m^3) in traction mode");
        if (!(p.ksArea >= 0 && std::isfinite(p.ksArea))) throw Error("contact law: ks_area must be >= 0 (N/m^3)");
    } else {
        if (!positive(p.kn)) throw Error("contact law: kn must be positive (N/m)");
        if (!(p.ks >= 0 && std::isfinite(p.ks))) throw Error("contact law: ks must be >= 0 (N/m)");
    }
    if (!(p.dampingRatio >= 0 && p.dampingRatio < 1)) throw Error("contact law: damping ratio must lie in [0, 1)");
    if (p.restitution != 0) {
        if (!(p.restitution > 0 && p.restitution <= 1)) throw Error("contact law: restitution must lie in (0, 1]");
        p_.dampingRatio = p.mode == LinearLawParams::Mode::deepest ? dampingRatioForRestitution(p.restitution)
                                                                   : dampingRatioForRestitutionQuadratic(p.restitution);
    }
}

NodeWeight LinearContactLaw::weight() const
{
    return p_.mode == LinearLawParams::Mode::traction ? NodeWeight::area : NodeWeight::unit;
}

double LinearContactLaw::minimumStiffness(double smallestNodeArea) const
{
    return p_.mode == LinearLawParams::Mode::traction ? p_.knArea * smallestNodeArea : p_.kn;
}

ContactForce LinearContactLaw::force(const ContactGeometry& g, const Eigen::Vector3d& vRel, double mEff, double mu, double dt,
                                     ContactHistory& h) const
{
    ContactForce f;
    const double sn = g.S.norm();
    if (!g.touching() || !(sn > 0)) {
        h = ContactHistory{};
        return f;
    }
    const Eigen::Vector3d n = g.S / sn;  // from the second body towards the first
    Eigen::Vector3d Fe, Me;
    double kt, ratio;
    switch (p_.mode) {
    case LinearLawParams::Mode::node:
        Fe = p_.kn * g.S, Me = p_.kn * g.M, kt = p_.kn * g.W, ratio = p_.ks / p_.kn;
        f.energy = 0.5 * p_.kn * g.WDD;
        break;
    case LinearLawParams::Mode::traction:
        Fe = p_.knArea * g.S, Me = p_.knArea * g.M, kt = p_.knArea * g.W, ratio = p_.ksArea / p_.knArea;
        f.energy = 0.5 * p_.knArea * g.WDD;
        break;
    default:
        Fe = p_.kn * g.depth * n, Me = (g.point - g.centre).cross(Fe), kt = p_.kn, ratio = p_.ks / p_.kn;
        f.energy = 0.5 * p_.kn * g.depth * g.depth;
    }
    f.stiffness = kt;
    const double vn = vRel.dot(n);
    double fn = Fe.norm() - 2 * p_.dampingRatio * std::sqrt(mEff * kt) * vn;
    Eigen::Vector3d Fd = (fn - Fe.norm()) * n;
    if (fn < 0 && p_.noAttraction) fn = 0, Fd = -Fe;
    // Tangential spring: rotate the kept force into the new tangent plane, add the increment, cap.
    const double kst = ratio * kt;
    Eigen::Vector3d s = h.shear;
    const double s0 = s.norm();
    s -= n * n.dot(s);
    if (s0 > 0 && s.norm() > 0) s *= s0 / s.norm();
    s -= kst * (vRel - vn * n) * dt;
    h.sliding = false;
    const double cap = mu * std::max(fn, 0.0), sNorm = s.norm();
    if (sNorm > cap) {
        s = sNorm > 0 ? Eigen::Vector3d(s * (cap / sNorm)) : Eigen::Vector3d::Zero();
        h.sliding = true;
    }
    h.shear = s;
    if (kst > 0) f.energy += 0.5 * s.squaredNorm() / kst;
    f.normal = Fe + Fd;
    f.tangential = s;
    f.moment = Me + (g.point - g.centre).cross(Fd + s);
    return f;
}

double dampingRatioForRestitution(double e)
{
    if (!(e > 0 && e <= 1)) throw Error("restitution coefficient must lie in (0, 1]");
    const double l = std::log(e);
    return -l / std::sqrt(M_PI * M_PI + l * l);
}

double restitutionQuadratic(double zeta)
{
    // Scaled: m = K = v0 = 1, so u'' = -u^2 - 2 zeta sqrt(2u) u' from u = 0, u' = 1 until u = 0.
    auto acc = [zeta](double u, double v) { return u <= 0 ? 0.0 : -(u * u + 2 * zeta * std::sqrt(2 * u) * v); };
    const double dt = 1e-4;
    double u = 0, v = 1, t = 0;
    do {
        const double k1u = v, k1v = acc(u, v), k2u = v + 0.5 * dt * k1v, k2v = acc(u + 0.5 * dt * k1u, v + 0.5 * dt * k1v);
        const double k3u = v + 0.5 * dt * k2v, k3v = acc(u + 0.5 * dt * k2u, v + 0.5 * dt * k2v);
        const double k4u = v + dt * k3v, k4v = acc(u + dt * k3u, v + dt * k3v);
        u += dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    } while (u > 0 && (t += dt) < 100);  // a heavily damped contact creeps back: stop it there
    return std::max(-v, 0.0);
}

double dampingRatioForRestitutionQuadratic(double e)
{
    if (!(e > 0 && e <= 1)) throw Error("restitution coefficient must lie in (0, 1]");
    if (e == 1) return 0;
    double lo = 0, hi = 0.999;
    if (restitutionQuadratic(hi) > e)
        throw Error("restitution " + num(e) + " is below what a d^2 contact with zeta < 1 gives (" + num(restitutionQuadratic(hi)) + ")");
    for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (restitutionQuadratic(mid) > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace lsgrain
