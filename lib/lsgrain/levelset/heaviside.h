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

}  // namespace lsgrain
