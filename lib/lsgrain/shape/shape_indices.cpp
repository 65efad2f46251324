#include "lsgrain/shape/shape_indices.h"

#include <algorithm>
#include <cmath>

namespace lsgrain {

std::string zinggClass(double F, double E)
{
    const double lim = 2.0 / 3.0;
    if (E > lim) return F > lim ? "equant" : "oblate";
    return F > lim ? "prolate" : "bladed";
}

ShapeIndices shapeIndices(const MassProperties& mp, const SurfaceMeasures& surface)
{
    ShapeIndices s;
    s.deq = std::cbrt(6.0 * mp.volume / M_PI);
    const Eigen::Vector3d& I = mp.principalMoments;
    double axes[3];  // full lengths 2a_i
    for (int i = 0; i < 3; ++i) {
        const double a2 = 5.0 * (I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]) / (2.0 * mp.mass);
        axes[i] = 2.0 * std::sqrt(std::max(a2, 0.0));
    }
    std::sort(axes, axes + 3);
    s.S = axes[0];
    s.I = axes[1];
    s.L = axes[2];
    s.flakiness = s.I > 0.0 ? s.S / s.I : 0.0;
    s.elongation = s.L > 0.0 ? s.I / s.L : 0.0;
    s.zingg = zinggClass(s.flakiness, s.elongation);
    s.alphaPDeg = surface.alphaPDeg;
    s.area = surface.area;
    s.sphericity = surface.area > 0.0 ? std::cbrt(M_PI) * std::pow(6.0 * mp.volume, 2.0 / 3.0) / surface.area : 0.0;
    return s;
}

}  // namespace lsgrain
