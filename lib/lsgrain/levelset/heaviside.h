// Smoothed Heaviside of the paper's Appendix (A.1), with the 1/pi the printed equation lost:
//   H(x) = 0 for x <= -eps,  (1 + x/eps + sin(pi x/eps)/pi)/2 for |x| < eps,  1 for x >= eps.
// Mass weights use H(-phi): 1 deep inside (phi < 0), 0 outside. eps in the same units as x.
#pragma once
#include <cmath>

namespace lsgrain {

inline double heaviside(double x, double eps)
{
    if (x <= -eps) return 0.0;
    if (x >= eps) return 1.0;
    const double r = x / eps;
    return 0.5 * (1.0 + r + std::sin(M_PI * r) / M_PI);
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
