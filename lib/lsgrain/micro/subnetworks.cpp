#include "lsgrain/micro/subnetworks.h"

#include "lsgrain/error.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lsgrain {

double contactDeviationAngle(const Eigen::Vector3d& r, const Eigen::Vector3d& outwardNormal)
{
    const double rn = r.norm() * outwardNormal.norm();
    if (!(rn > 0)) return 0;
    return std::acos(std::clamp(r.dot(outwardNormal) / rn, -1.0, 1.0)) * 180 / M_PI;
}

double Subnetworks::eq10() const
{
    double s = 0;
    for (const auto& g : groups) s += g.ratio() * (p != 0 ? g.p / p : 0);
    return s;
}

double Subnetworks::eq10Binned() const
{
    double s = 0;
    for (std::size_t j = 0; j + 1 < groups.size(); ++j) s += groups[j].ratio() * (p != 0 ? groups[j].p / p : 0);
    return s;
}

Subnetworks contactSubnetworks(const ContactSnapshot& s, int groups, double widthDeg)
{
    if (groups < 1) throw Error("contact subnetworks: at least one group");
    if (!(widthDeg > 0 && groups * widthDeg <= 180)) throw Error("contact subnetworks: group width must be > 0 and groups x width <= 180 deg");
    Subnetworks out;
    out.groups.resize(std::size_t(groups) + 1);
    for (int j = 0; j <= groups; ++j) out.groups[std::size_t(j)].fromDeg = j * widthDeg, out.groups[std::size_t(j)].toDeg = (j + 1) * widthDeg;
    out.groups.back().toDeg = 180;
    const double V = s.volume();
    auto add = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& r, const Eigen::Vector3d& outward) {
        const double a = contactDeviationAngle(r, outward);
        const int j = std::min(int(a / widthDeg), groups);
        SubnetworkGroup& g = out.groups[std::size_t(j)];
        g.sigma -= f * r.transpose() / V;  // Eq. 8b, compression positive
        ++g.branches;
    };
    for (const ContactSample& c : s.contacts) {
        if (c.withWall()) continue;  // Eq. 7 counts body contacts only
        const Eigen::Vector3d f = c.fn + c.ft;
        add(f, c.ra, -c.normal);  // the normal points from b to a: a's outward normal is -n
        add(-f, c.rb, c.normal);
    }
    for (const auto& g : out.groups) out.sigma += g.sigma;
    const Eigen::Matrix3d sym = 0.5 * (out.sigma + out.sigma.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
    const Eigen::Vector3d e1 = es.eigenvectors().col(2), e3 = es.eigenvectors().col(0);
    out.p = sym.trace() / 3, out.q = es.eigenvalues()[2] - es.eigenvalues()[0];
    for (auto& g : out.groups) {
        const Eigen::Matrix3d gs = 0.5 * (g.sigma + g.sigma.transpose());
        g.p = gs.trace() / 3;
        g.q = e1.dot(gs * e1) - e3.dot(gs * e3);
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(gs, Eigen::EigenvaluesOnly).eigenvalues();
        g.qOwn = ev[2] - ev[0];
        g.weight = out.p != 0 ? g.p / out.p : 0;
    }
    return out;
}

}  // namespace lsgrain
