// Smoothed Heaviside of the paper's Appendix (A.1), with the 1/pi the printed equation lost:
//   H(x) = 0 for x <= -eps,  (1 + x/eps + sin(pi x/eps)/pi)/2 for |x| < eps,  1 for x >= eps.
// Mass weights use H(-phi): 1 deep inside (phi < 0), 0 outside. eps in the same units as x.
#pragma once
#include <cmath>
#include <vector>

namespace lsgrain {

/// sin(pi r) for |r| <= 1: Taylor polynomial to degree 15 on |pi r| <= pi/2 (|error| < 1e-11),
/// several times faster than std::sin, which the band sums of the flow call every step.
inline double sinPi(double r)
{
    double a = std::abs(r);
    if (a > 0.5) a = 1.0 - a;
    const double z = M_PI * a, z2 = z * z;
    const double s =
        z * (1.0 + z2 * (-1.0 / 6 + z2 * (1.0 / 120 + z2 * (-1.0 / 5040 + z2 * (1.0 / 362880 + z2 * (-1.0 / 39916800 +
             z2 * (1.0 / 6227020800.0 + z2 * (-1.0 / 1307674368000.0))))))));
    return r < 0 ? -s : s;
}

inline double heaviside(double x, double eps)
{
    if (x <= -eps) return 0.0;
    if (x >= eps) return 1.0;
    const double r = x / eps;
    return 0.5 * (1.0 + r + sinPi(r) / M_PI);
}

/// Voxel weight of the mass integral: H(-phi) (A.1), and with `corrected` minus the smoothing bias
/// c eps^2 d2/dt2 sum H(t - phi) (c = 1/6 - 1/pi^2, second difference with step h), see
/// docs/method.md. Needs phi exact to |phi| < eps + h. All lengths in the same unit.
struct MassWeight {
    double eps = 0.0, h = 0.0, kappa = 0.0;

    MassWeight(double voxel, double epsilonVoxels, bool corrected)
        : eps(epsilonVoxels * voxel), h(voxel),
          kappa(corrected ? (1.0 / 6.0 - 1.0 / (M_PI * M_PI)) * epsilonVoxels * epsilonVoxels : 0.0)
    {
    }
    double operator()(double phi) const
    {
        const double w0 = heaviside(-phi, eps);
        if (kappa == 0.0 || std::abs(phi) >= eps + h) return w0;
        return w0 - kappa * (heaviside(h - phi, eps) - 2.0 * w0 + heaviside(-h - phi, eps));
    }
};

}  // namespace lsgrain

namespace lsgrain {

/// MassWeight in voxel units tabulated for the flow's per-step band sums: w(u), u = phi/dx, by
/// linear interpolation between nodes 1/512 voxel apart (the nodes include the kinks at
/// +-eps, +-eps+-1). Error <= h^2/8 max|w''| < 1e-6 per voxel, i.e. < 1e-6 of the band's voxel
/// count in volume, far below the mass-loss tolerance.
class MassWeightTable {
public:
    static constexpr int kPerVoxel = 512;
    MassWeightTable(double epsilonVoxels, bool corrected)
    {
        const MassWeight w(1.0, epsilonVoxels, corrected);
        reach_ = epsilonVoxels + (corrected ? 1.0 : 0.0);
        const int n = int(std::ceil(reach_ * kPerVoxel));
        reach_ = double(n) / kPerVoxel;
        table_.resize(2 * n + 2);
        for (int i = 0; i <= 2 * n + 1; ++i) table_[i] = w(double(i) / kPerVoxel - reach_);
    }
    double reach() const { return reach_; }  ///< w = 1 for u <= -reach, 0 for u >= reach
    /// w(u), u = phi / dx
    double operator()(double u) const
    {
        if (u <= -reach_) return 1.0;
        if (u >= reach_) return 0.0;
        const double s = (u + reach_) * kPerVoxel;
        const int i = int(s);
        const double f = s - i;
        return table_[i] + f * (table_[i + 1] - table_[i]);
    }

private:
    double reach_ = 0;
    std::vector<double> table_;
};

}  // namespace lsgrain
