#include "lsgrain/clumps/clump_coverage.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace lsgrain {

ClumpCoverage::ClumpCoverage(const openvdb::CoordBBox& box, double voxel, double epsilonVoxels)
    : phi_(box, std::numeric_limits<float>::max()), voxel_(voxel), weight_(epsilonVoxels, true),
      reach_(weight_.reach())
{
}

/// f(index, i, j, k, d): every voxel of the box within r + reach of the centre, d = |x - c| - r (voxels).
template <class F>
void ClumpCoverage::forEachVoxel(const SphereCandidate& s, F&& f) const
{
    const double R = s.r + reach_;
    const int e = int(std::ceil(R));
    const int k0 = std::max(0, s.k - e), k1 = std::min(phi_.nz - 1, s.k + e);
    const int j0 = std::max(0, s.j - e), j1 = std::min(phi_.ny - 1, s.j + e);
    const int i0 = std::max(0, s.i - e), i1 = std::min(phi_.nx - 1, s.i + e);
    const double R2 = R * R;
    for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j) {
            const double dyz = double(j - s.j) * (j - s.j) + double(k - s.k) * (k - s.k);
            if (dyz >= R2) continue;
            for (int i = i0; i <= i1; ++i) {
                const double d2 = dyz + double(i - s.i) * (i - s.i);
                if (d2 >= R2) continue;
                f(phi_.index(i, j, k), i, j, k, std::sqrt(d2) - s.r);
            }
        }
}

double ClumpCoverage::gain(const SphereCandidate& s) const
{
    double g = 0;
    forEachVoxel(s, [&](std::size_t n, int, int, int, double d) {
        const double cur = phi_.values[n];
        if (cur <= -reach_ || d >= cur) return;
        g += weight_(d) - weight_(std::min(cur, reach_));
    });
    return g;
}

void ClumpCoverage::add(const SphereCandidate& s)
{
    const double ci = 0.5 * (phi_.nx - 1), cj = 0.5 * (phi_.ny - 1), ck = 0.5 * (phi_.nz - 1);
    DenseField& phi = phi_;
    forEachVoxel(s, [&](std::size_t n, int i, int j, int k, double d) {
        const double cur = phi.values[n];
        if (d >= cur) return;
        phi.values[n] = float(d);
        const double dw = weight_(d) - weight_(std::min(cur, reach_));
        if (dw == 0.0) return;
        const double x[3] = {i - ci, j - cj, k - ck};
        s0_ += dw;
        for (int a = 0; a < 3; ++a) {
            s1_[a] += dw * x[a];
            for (int b = 0; b < 3; ++b) s2_[a][b] += dw * x[a] * x[b];
        }
    });
}

double ClumpCoverage::volume() const { return s0_ * voxel_ * voxel_ * voxel_; }

Eigen::Vector3d ClumpCoverage::principalMoments(double density) const
{
    if (!(s0_ > 0)) return Eigen::Vector3d::Zero();
    Eigen::Matrix3d S;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) S(a, b) = s2_[a][b] - s1_[a] * s1_[b] / s0_ + (a == b ? s0_ / 12.0 : 0.0);
    const double h5 = std::pow(voxel_, 5);
    const Eigen::Matrix3d J = (S.trace() * Eigen::Matrix3d::Identity() - S) * (density * h5);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J, Eigen::EigenvaluesOnly);
    return es.eigenvalues();
}

}  // namespace lsgrain
