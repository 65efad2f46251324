// Gaussian and mean curvature of a level set from second-order central differences on the
// 19-point stencil (centre, 6 face and 12 edge neighbours): Eq. 4 (K) and Eq. 5 (kappa = k1 + k2,
// which is what Eq. 5's expression evaluates to; its sign is the paper's H). Values in voxel units:
// `p` points at the centre of a block with strides sx, sy, 1; results are K dx^2, kappa dx, |grad|.
#pragma once
#include <cmath>

namespace lsgrain {

struct Curvature {
    double gauss = 0.0;    ///< K = k1 k2, times dx^2
    double kappa = 0.0;    ///< k1 + k2, times dx (positive where convex)
    double normGrad = 0.0; ///< |grad phi| in voxel units (1 for a distance field)
};

template<typename T>
inline Curvature curvatureAt(const T* p, int sx, int sy)
{
    const double c = p[0];
    const double px = 0.5 * (double(p[sx]) - p[-sx]), py = 0.5 * (double(p[sy]) - p[-sy]),
                 pz = 0.5 * (double(p[1]) - p[-1]);
    const double g2 = px * px + py * py + pz * pz;
    Curvature k;
    if (g2 <= 1e-12) return k;
    const double pxx = double(p[sx]) - 2 * c + p[-sx], pyy = double(p[sy]) - 2 * c + p[-sy],
                 pzz = double(p[1]) - 2 * c + p[-1];
    const double pxy = 0.25 * (double(p[sx + sy]) - p[sx - sy] - p[-sx + sy] + p[-sx - sy]);
    const double pxz = 0.25 * (double(p[sx + 1]) - p[sx - 1] - p[-sx + 1] + p[-sx - 1]);
    const double pyz = 0.25 * (double(p[sy + 1]) - p[sy - 1] - p[-sy + 1] + p[-sy - 1]);
    const double x2 = px * px, y2 = py * py, z2 = pz * pz;
    // Eq. 4 numerator
    const double kn = x2 * (pyy * pzz - pyz * pyz) + y2 * (pxx * pzz - pxz * pxz) + z2 * (pxx * pyy - pxy * pxy) +
                      2 * (px * py * (pxz * pyz - pxy * pzz) + px * pz * (pxy * pyz - pxz * pyy) +
                           py * pz * (pxy * pxz - pyz * pxx));
    // Eq. 5 numerator
    const double hn = x2 * (pyy + pzz) + y2 * (pxx + pzz) + z2 * (pxx + pyy) -
                      2 * (px * py * pxy + px * pz * pxz + py * pz * pyz);
    const double g = std::sqrt(g2);
    k.gauss = kn / (g2 * g2);
    k.kappa = hn / (g2 * g);
    k.normGrad = g;
    return k;
}

}  // namespace lsgrain
